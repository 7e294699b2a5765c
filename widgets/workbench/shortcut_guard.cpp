#include "workbench/shortcut_guard.h"

#include <QAbstractSpinBox>
#include <QKeyEvent>
#include <QLineEdit>

namespace pfslam {

namespace {

// The spin box that `object` is or belongs to (its internal line edit), or null.
QAbstractSpinBox* spinBoxOf(QObject* object) {
  if (auto* box = qobject_cast<QAbstractSpinBox*>(object)) return box;
  if (qobject_cast<QLineEdit*>(object)) return qobject_cast<QAbstractSpinBox*>(object->parent());
  return nullptr;
}

// Space or a letter, no modifier other than the keypad's: a workbench shortcut key that
// a number never contains (the exponent 'e' is not accepted by Qt's spin boxes either).
bool isOneKeyShortcut(const QKeyEvent& key) {
  if ((key.modifiers() & ~Qt::KeypadModifier) != Qt::NoModifier) return false;
  return key.key() == Qt::Key_Space || (key.key() >= Qt::Key_A && key.key() <= Qt::Key_Z);
}

}  // namespace

bool ShortcutGuard::eventFilter(QObject* watched, QEvent* event) {
  if (event->type() != QEvent::ShortcutOverride) return false;
  QAbstractSpinBox* box = spinBoxOf(watched);
  if (!box || !isOneKeyShortcut(*static_cast<QKeyEvent*>(event))) return false;
  // A value typed but not yet committed is applied before the shortcut acts.
  box->interpretText();
  event->ignore();  // not overridden: the shortcut map delivers the key to its action
  return true;
}

}  // namespace pfslam
