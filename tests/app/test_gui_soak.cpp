// GUI soak (label soak; issue 16): PFSLAM_SOAK_ITERATIONS (default 24; CI may raise it to 100)
// rounds of {run, cancel (pause), change a parameter mid-run, restart, step, export a
// figure, switch engines, open another dataset} on the built-in demo worlds, then
// close. Deterministic: the parameter change, restart and step act on a paused run, so
// no round races the run at full speed (the worker handles commands in order), and the
// waits are on the session's own run and event counters, never on time. Asserts: every round's
// frames arrive and its figure is written; RSS after the loop within 10 % of RSS after the first
// rounds (no leak); no VTK error or warning text (vtkStringOutputWindow); and the final run's
// trajectory identical to a clean run with the same options in a fresh window. The export step
// exercises the figure export → restart path that crashed (workbench "Crash fix:" commit).
#include <QtTest>

#include <QSignalSpy>
#include <QSpinBox>
#include <fstream>

#include <vtkNew.h>
#include <vtkOutputWindow.h>
#include <vtkStringOutputWindow.h>

#include "bridge/vtk_view_widget.h"
#include "panels/parameters_panel.h"
#include "support/temp_dir.h"
#include "workbench/figure_exporter.h"
#include "workbench/main_window.h"
#include "workbench/session_controller.h"
#include "workbench/workbench_actions.h"

using namespace pfslam;

namespace {

constexpr int kWaitMs = 180000;

double rssMb() {
  std::ifstream status("/proc/self/status");
  for (std::string line; std::getline(status, line);) {
    if (line.rfind("VmRSS:", 0) == 0) return std::stod(line.substr(6)) / 1024.0;
  }
  return 0.0;
}

int iterations() {
  bool ok = false;
  const int n = qEnvironmentVariableIntValue("PFSLAM_SOAK_ITERATIONS", &ok);
  return ok && n > 0 ? n : 24;  // RSS is compared after round 10 (datasets reopen every 4)
}

bool waitForFrame(MainWindow& w, const std::function<bool(const RunFrame&)>& ready) {
  return QTest::qWaitFor(
      [&] {
        const RunFramePtr f = w.session().latestFrame();
        return f && ready(*f);
      },
      kWaitMs);
}

// Opens `path` ("demo", "demo:2") and waits for it and its first frame.
bool openAndWait(MainWindow& w, const QString& path) {
  QSignalSpy opened(&w.session(), &SessionController::datasetOpened);
  w.openPath(path);
  return opened.wait(kWaitMs) &&
         waitForFrame(w, [](const RunFrame& f) { return f.primary && f.total > 0; });
}

// Sets the particle count; true when it changed (a new run starts).
bool setParticles(MainWindow& w, int n) {
  auto* box = qobject_cast<QSpinBox*>(w.parametersPanel()->field("filter.particles"));
  if (box == nullptr) qFatal("no filter.particles field");
  const bool changed = box->value() != n;
  box->setValue(n);
  return changed;
}

// Opens `dataset`, sets the particles, runs to the end; the primary trajectory.
std::vector<TimedPose> runToEnd(MainWindow& w, int particles) {
  w.session().setSpeed(0.0);
  setParticles(w, particles);
  w.actions().restart->trigger();
  if (!w.session().running()) w.actions().runPause->trigger();
  if (!waitForFrame(w, [](const RunFrame& f) { return f.primary && f.done == f.total; })) return {};
  return w.session().latestFrame()->primary->trajectory;
}

}  // namespace

class TestGuiSoak : public QObject {
  Q_OBJECT
 public:
  static void initMain() { VtkViewWidget::setDefaultSurfaceFormat(); }

 private slots:
  void soak() {
    vtkNew<vtkStringOutputWindow> vtkLog;
    vtkOutputWindow::SetInstance(vtkLog);
    test::TempDir tmp;
    StartupOptions start;
    start.path.clear();  // opened below, with the signal watched
    auto window = std::make_unique<MainWindow>(start);
    window->show();
    QVERIFY(openAndWait(*window, "demo"));
    window->session().setSpeed(0.0);
    const int n = iterations();
    const int warmup = std::min(10, std::max(1, n / 2));
    double rssWarm = 0.0;
    for (int i = 0; i < n; ++i) {
      MainWindow& w = *window;
      // Run (explicitly, not the run/pause toggle: the window's running state arrives
      // by a queued signal) until the run has moved 5 events past where it was.
      const std::size_t from = w.session().latestFrame() ? w.session().latestFrame()->done : 0;
      QSignalSpy runningChanged(&w.session(), &SessionController::runningChanged);
      w.session().run();
      QVERIFY2(QTest::qWaitFor([&] { return !runningChanged.isEmpty(); }, kWaitMs) &&
                   waitForFrame(w, [&](const RunFrame& f) { return f.primary && f.done > from + 5; }),
               qPrintable(QString("round %1: no frames").arg(i)));
      // Cancel (pause) first, so that what follows cannot race the run to its end: the
      // worker handles the queued commands in order, and a paused run does not move.
      w.session().pause();
      QVERIFY(QTest::qWaitFor([&] { return !w.session().running(); }, kWaitMs));
      const std::size_t runs = w.session().runsStarted();
      // Mid-run (paused at event > 5): a new run from event 0, then a restart of it.
      const std::size_t expected = runs + (setParticles(w, 20 + (i + 1) % 3) ? 2 : 1);
      w.actions().restart->trigger();
      // Both new runs start paused at event 0; the previous run's frames were past
      // event 5, so a frame at event 0 after both started is the restarted run's.
      QVERIFY2(QTest::qWaitFor(
                   [&] {
                     const RunFramePtr f = w.session().latestFrame();
                     return w.session().runsStarted() >= expected && f && f->primary && f->done == 0;
                   },
                   kWaitMs),
               qPrintable(QString("round %1: no restarted run (runs %2 → %3)")
                              .arg(i)
                              .arg(runs)
                              .arg(w.session().runsStarted())));
      QVERIFY(!w.session().running());
      w.actions().step->trigger();  // one filter step: to the end of the first scan update
      QVERIFY2(waitForFrame(w, [](const RunFrame& f) { return f.done > 0; }),
               qPrintable(QString("round %1: step did nothing").arg(i)));
      const RunFramePtr stepped = w.session().latestFrame();
      QVERIFY2(stepped->primary->scansProcessed == 1 && stepped->done < stepped->total,
               qPrintable(QString("round %1: step gave %2 scans at event %3 of %4")
                              .arg(i)
                              .arg(stepped->primary->scansProcessed)
                              .arg(stepped->done)
                              .arg(stepped->total)));
      FigureRequest figure;
      figure.width = 400;
      figure.height = 300;
      figure.target = tmp / ("figure" + std::to_string(i % 2) + ".png");
      w.writeFigure(figure);
      QVERIFY(std::filesystem::file_size(figure.target) > 1000);
      w.setEngines("pf", i % 2 == 0 ? QString() : QString("dr"));
      if (i % 4 == 3) {
        QVERIFY(openAndWait(w, (i / 4) % 2 == 0 ? "demo:2" : "demo"));
        w.session().setSpeed(0.0);
      }
      if (i + 1 == warmup) rssWarm = rssMb();
    }
    const double rssEnd = rssMb();
    qInfo("soak: %d rounds, RSS %.1f MB after %d, %.1f MB at the end", n, rssWarm, warmup, rssEnd);
    QVERIFY2(rssEnd <= 1.10 * rssWarm,
             qPrintable(QString("RSS grew from %1 to %2 MB").arg(rssWarm).arg(rssEnd)));

    QVERIFY(openAndWait(*window, "demo"));
    window->setEngines("pf", "dr");
    const std::vector<TimedPose> soaked = runToEnd(*window, 25);
    window.reset();  // close
    auto clean = std::make_unique<MainWindow>(start);
    clean->show();
    QVERIFY(openAndWait(*clean, "demo"));
    clean->setEngines("pf", "dr");
    const std::vector<TimedPose> reference = runToEnd(*clean, 25);
    clean.reset();
    QVERIFY(!reference.empty());
    QCOMPARE(soaked.size(), reference.size());
    for (std::size_t k = 0; k < soaked.size(); ++k) {
      QVERIFY2(soaked[k].pose.x == reference[k].pose.x && soaked[k].pose.y == reference[k].pose.y &&
                   soaked[k].pose.theta == reference[k].pose.theta,
               qPrintable(QString("pose %1 differs from the clean run").arg(k)));
    }
    const std::string vtkText = vtkLog->GetOutput();
    QVERIFY2(
        vtkText.find("ERROR") == std::string::npos && vtkText.find("Warning") == std::string::npos,
        vtkText.c_str());
    vtkOutputWindow::SetInstance(nullptr);
  }
};

QTEST_MAIN(TestGuiSoak)
#include "test_gui_soak.moc"
