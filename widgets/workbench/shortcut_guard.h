#pragma once
// ShortcutGuard: keeps the workbench's one-key shortcuts (Space = Run/Pause, S = Step,
// R = Restart, F = Fit, …) global while a numeric field has the keyboard focus.
// Qt hands a focused spin box a ShortcutOverride for printable keys, so Space typed
// into the "Particles" field edited the value instead of pausing the run. The guard,
// installed on the application, refuses that override for unmodified letter and space
// keys when the focus is a spin box (those keys are never part of a number): the
// shortcut fires, after the field's pending text is committed. A text field
// (QLineEdit, a combo box's editor) keeps every key while it is edited.
#include <QObject>

namespace pfslam {

class ShortcutGuard : public QObject {
  Q_OBJECT
 public:
  using QObject::QObject;

 protected:
  bool eventFilter(QObject* watched, QEvent* event) override;
};

}  // namespace pfslam
