#pragma once
// PlaybackPanel: run/pause, single step, restart (the main window's actions), the
// playback speed, a timeline slider over the recorded snapshots, the current time and
// step, a progress bar and the estimated time to the end of the run.
#include <QWidget>

class QAction;
class QComboBox;
class QLabel;
class QProgressBar;
class QSlider;

namespace pfslam {

struct RunFrame;

struct PlaybackActions {
  QAction* runPause = nullptr;
  QAction* step = nullptr;
  QAction* restart = nullptr;
};

class PlaybackPanel : public QWidget {
  Q_OBJECT
 public:
  PlaybackPanel(const PlaybackActions& actions, QWidget* parent = nullptr);

  // Speed factors offered: 0 = as fast as possible, else × real time.
  double speed() const;
  // Shows the live frame; `etaSeconds` < 0 when unknown.
  void showProgress(const RunFrame& frame, double etaSeconds);
  // Number of recorded frames the slider scrubs over; keeps following the newest one
  // unless the user moved the slider away from it.
  void setRecordedCount(int count);
  // True while the slider is at the newest recorded frame (the view follows the run).
  bool followsLive() const;
  void resetTimeline();
  // Scans in the run's time range: the step label says "scan k of N" beside the event
  // count.
  void setScanCount(std::size_t scans) { scans_ = scans; }
  // Moves the timeline to recorded frame `index` (as a user's drag does: scrubbed()).
  void showRecorded(int index);

  QSlider* timeline() const { return timeline_; }
  QComboBox* speedBox() const { return speed_; }
  QLabel* stepLabel() const { return step_; }

 signals:
  void speedChanged(double factor);
  // The user moved the slider to recorded frame `index`; `live` when at the newest.
  void scrubbed(int index, bool live);

 private:
  QComboBox* speed_;
  QSlider* timeline_;
  QLabel* time_;
  QLabel* step_;
  QLabel* eta_;
  QProgressBar* progress_;
  std::size_t scans_ = 0;
};

}  // namespace pfslam
