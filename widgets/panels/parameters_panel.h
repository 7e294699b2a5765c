#pragma once
// ParametersPanel: the SLAM options as a form — particles and resampling, motion noise
// (σ and α1–α4), laser-grid correlation, the occupancy grid, texture and the "rbpf"
// engine's options — each field with the unit, range and help of its row in the option
// schema (slamOptionTable(); panels/option_fields.h); an edit is parsed like a preset
// and refused with the parser's message when invalid; presets (load, save as, reset to
// default) through slam's JSON functions. Fields that alter the estimate emit
// optionsChanged(…, true) (the run restarts); the occupied/free thresholds only change
// the thresholded view and the exported map and emit optionsChanged(…, false).
// Fields whose value differs from the preset shown are marked (bold label, a reset
// button beside the field that restores the preset's value); a new dataset's preset
// keeps the user's edits on top of it (setPresetKeepingEdits), shown as
// "Preset: carmen.json (modified)".
#include <functional>
#include <vector>

#include <QString>
#include <QWidget>

#include "slam/slam_options.h"

class QComboBox;
class QDoubleSpinBox;
class QFormLayout;
class QLabel;
class QSpinBox;

namespace pfslam {

struct OptionLook;

class ParametersPanel : public QWidget {
  Q_OBJECT
 public:
  explicit ParametersPanel(QWidget* parent = nullptr);

  const SlamOptions& options() const { return options_; }
  // The preset the form started from ("demo.json"; empty = built-in defaults).
  const QString& presetName() const { return presetName_; }
  // Shows `options` (no signal); `source` names the preset shown ("demo.json").
  void setOptions(const SlamOptions& options, const QString& source);
  // Shows `preset` as the new base (no signal) with the fields the user edited against
  // the previous preset kept at their edited values; returns the keys kept (empty: the
  // form shows `preset` as it is).
  QStringList setPresetKeepingEdits(const SlamOptions& preset, const QString& source);
  // Keys (JSON paths) of the fields that differ from the preset shown.
  QStringList editedKeys() const;
  // Puts field `key` back to the preset's value (emits optionsChanged when it changed).
  void resetField(const QString& key);
  // The preset's options the form started from (edits excluded).
  const SlamOptions& presetOptions() const { return preset_; }

  // Loads a preset file into the form and emits optionsChanged; throws ConfigError. The
  // renamed keys of an older preset are migrated and said through presetError.
  void loadPreset(const QString& file);
  // Writes the form as a preset file (atomically); throws on failure.
  void savePreset(const QString& file) const;
  // The preset family of the current dataset ("demo", "carmen", …) for Reset.
  void setDefaultPreset(const QString& name) { defaultPreset_ = name; }
  // Resets to the default preset of the dataset (or the built-in defaults).
  void resetToDefault();

  // The run's memory/time estimate (workbench/run_cost_guard.h), shown under the
  // particle and resolution fields; `warn` colours it.
  void setCostText(const QString& text, bool warn);

  // The field with objectName `key` (the option's JSON path, e.g. "filter.particles").
  QWidget* field(const QString& key) const;

 signals:
  void optionsChanged(const pfslam::SlamOptions& options, bool restartNeeded);
  // A preset replaced the form (sent before optionsChanged): other panels showing
  // parts of the options (the dataset panel's sensor fields) refresh from it.
  void presetApplied();
  // A preset action failed (message names the file and the problem).
  void presetError(const QString& message);
  // An edit was refused by the option parser (the message names the key); the form
  // shows the value still in force.
  void editRejected(const QString& message);

 private:
  // A field for the schema's option `key` (range, unit, tooltip from its row); edits go
  // through applyEdit. `restart` = false for display-only options.
  void addOption(QFormLayout* form, const char* key, const QString& label, const OptionLook& look,
                 bool restart = true);
  // Parses the form with `value` for `option` as a preset would be parsed: valid → kept
  // and optionsChanged; invalid → the parser's message shown (editRejected), not applied.
  void applyEdit(const OptionField<SlamOptions>& option, const nlohmann::json& value, bool restart);
  QWidget* buildPresetRow();
  QWidget* buildFilterGroup();
  QWidget* buildMotionGroup();
  QWidget* buildCorrelationGroup();
  QWidget* buildMapGroup();
  QWidget* buildTextureGroup();
  QWidget* buildRbpfGroup();  // parameters_panel_rbpf.cpp
  // One field of the form: how to compare it with the preset and copy it back.
  struct TrackedField {
    QString key;
    QWidget* field = nullptr;
    QWidget* label = nullptr;
    QWidget* reset = nullptr;
    bool restart = true;
    std::function<bool(const SlamOptions&, const SlamOptions&)> same;
    std::function<void(SlamOptions&, const SlamOptions&)> copy;
  };
  // Adds the row (label, field, reset button) and remembers the field.
  void addTracked(QFormLayout* form, const QString& label, TrackedField tracked);
  void updateMarks();
  void showSource();
  void refreshForm();
  void changed(bool restart);

  SlamOptions options_;
  SlamOptions preset_;  // the preset shown, without the user's edits
  std::vector<TrackedField> tracked_;
  QString defaultPreset_ = "default";
  QString presetName_;
  QLabel* source_ = nullptr;
  QLabel* error_ = nullptr;                     // the parser's message for a refused edit
  QLabel* particleCost_ = nullptr;              // setCostText(), under filter.particles
  QLabel* gridCost_ = nullptr;                  // setCostText(), under mapping.resolution
  std::vector<std::function<void()>> loaders_;  // push options_ into each field
};

}  // namespace pfslam
