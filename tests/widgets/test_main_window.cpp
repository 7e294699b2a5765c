// The main window as a user meets it (GL: runs under xvfb-run), on a small CARMEN log
// written by the test (a robot driving down a 10 m × 6 m room, 1° SICK-like scans,
// odometry per scan and a .relations file beside it): drag and drop opens a dataset;
// window geometry, dock state and the recent list survive a restart (test-local
// QSettings); opening applies the dataset family's preset and builds the run once; the
// relations reach the plots and the report; any two engines can be compared; the FPS
// probe measures; closing in the middle of a run, or of a long step, stops the worker
// thread (run under ASan: nothing leaks); pause ends a long step.
#include <QtTest>

#include <QAction>
#include <QComboBox>
#include <QDockWidget>
#include <QDoubleSpinBox>
#include <QDragEnterEvent>
#include <QDropEvent>
#include <QLabel>
#include <QListWidget>
#include <QMimeData>
#include <QPlainTextEdit>
#include <QSettings>
#include <QSignalSpy>
#include <QSpinBox>
#include <QUrl>

#include <cmath>
#include <fstream>
#include <numbers>
#include <sstream>

#include <nlohmann/json.hpp>

#include "bridge/vtk_view_widget.h"
#include "panels/dataset_panel.h"
#include "panels/display_panel.h"
#include "panels/parameters_panel.h"
#include "panels/playback_panel.h"
#include "plots/plots_panel.h"
#include "slam/engine_factory.h"
#include "support/room_log.h"
#include "support/temp_dir.h"
#include "workbench/fps_probe.h"
#include "workbench/main_window.h"
#include "workbench/map_view.h"
#include "workbench/recent_datasets.h"
#include "workbench/session_controller.h"

using namespace pfslam;

namespace {

constexpr int kWaitMs = 120000;  // generous: the suite also runs under ASan
constexpr int kScans = 200;      // 0.1 s apart: a 20 s log
constexpr double kStep = 0.03;   // metres per scan along x

// The room log of tests/support/room_log.h, kScans scans kStep apart.
std::filesystem::path writeRoomLog(const std::filesystem::path& dir, const std::string& stem) {
  return test::writeRoomLog(dir, stem, kScans, kStep);
}

std::string readAll(const std::filesystem::path& file) {
  std::ifstream in(file, std::ios::binary);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

QString qpath(const std::filesystem::path& p) {
  return QString::fromStdString(p.string());
}

bool waitForFrame(MainWindow& window, const std::function<bool(const RunFrame&)>& ready) {
  return QTest::qWaitFor(
      [&] {
        const RunFramePtr f = window.session().latestFrame();
        return f && ready(*f);
      },
      kWaitMs);
}

// Waits until `path` is the open dataset and its first frame arrived.
bool waitForDataset(MainWindow& window, const QString& path) {
  return QTest::qWaitFor(
             [&] {
               const DatasetPtr d = window.session().dataset();
               return d && QString::fromStdString(d->sourcePath) == path;
             },
             kWaitMs) &&
         waitForFrame(window, [](const RunFrame& f) { return f.primary && f.total > 0; });
}

bool stepUpdates(MainWindow& window, std::size_t updates) {
  for (std::size_t i = 0; i < updates; ++i) window.actions().step->trigger();
  return waitForFrame(
      window, [&](const RunFrame& f) { return f.primary && f.primary->scansProcessed >= updates; });
}

// A CARMEN log of odometry alone (no LiDAR: dead reckoning runs alone and never makes a
// scan update, so one step would go to the end of the log): `lines` ODOM lines 0.01 s
// apart.
std::filesystem::path writeOdometryLog(const std::filesystem::path& dir, int lines) {
  const auto file = dir / "odometry-only.clf";
  std::ofstream log(file);
  for (int i = 0; i < lines; ++i) {
    const double t = 0.01 * i;
    log << "ODOM " << 0.001 * i << " 0.0 0.0 0.1 0.0 0.0 " << t << " nohost " << t << '\n';
  }
  return file;
}

StartupOptions noDataset() {
  StartupOptions o;
  o.path.clear();
  return o;
}

QDockWidget* dock(MainWindow& window, const char* name) {
  return window.findChild<QDockWidget*>(name);
}

}  // namespace

class TestMainWindow : public QObject {
  Q_OBJECT
 public:
  static void initMain() { VtkViewWidget::setDefaultSurfaceFormat(); }

 private:
  test::TempDir settingsDir_;
  test::TempDir dataDir_;
  std::filesystem::path log_;

 private slots:
  void initTestCase() {
    // Test-local settings: an INI file in a temporary folder, never the user's.
    QSettings::setDefaultFormat(QSettings::IniFormat);
    QSettings::setPath(QSettings::IniFormat, QSettings::UserScope, qpath(settingsDir_.path()));
    QCoreApplication::setOrganizationName("pfslam-tests");
    QCoreApplication::setApplicationName("main-window-test");
    QSettings().clear();
    log_ = writeRoomLog(dataDir_.path(), "room");
  }

  // Every test starts from the default window layout.
  void init() { QSettings().remove("window"); }

  void dropOpensTheDataset() {
    MainWindow window(noDataset());
    window.show();
    QVERIFY(QTest::qWaitForWindowExposed(&window));
    // A web address is refused.
    QMimeData web;
    web.setUrls({QUrl("https://example.invalid/room.clf")});
    QDragEnterEvent refused(QPoint(50, 50), Qt::CopyAction, &web, Qt::LeftButton, Qt::NoModifier);
    QCoreApplication::sendEvent(&window, &refused);
    QVERIFY(!refused.isAccepted());
    // A local file is accepted and dropped: it opens.
    QMimeData file;
    file.setUrls({QUrl::fromLocalFile(qpath(log_))});
    QDragEnterEvent enter(QPoint(50, 50), Qt::CopyAction, &file, Qt::LeftButton, Qt::NoModifier);
    QCoreApplication::sendEvent(&window, &enter);
    QVERIFY(enter.isAccepted());
    QDropEvent drop(QPointF(50, 50), Qt::CopyAction, &file, Qt::LeftButton, Qt::NoModifier);
    QCoreApplication::sendEvent(&window, &drop);
    QVERIFY(drop.isAccepted());
    QVERIFY(waitForDataset(window, qpath(log_)));
    QCOMPARE(window.session().dataset()->scans.size(), std::size_t(kScans));
    QVERIFY(window.windowTitle().contains("room"));
    QVERIFY(window.datasetPanel()->summaryView()->toPlainText().contains(qpath(log_)));
  }

  void geometryAndDocksAreRestored() {
    {
      MainWindow window(noDataset());
      window.show();
      QVERIFY(QTest::qWaitForWindowExposed(&window));
      window.resize(1500, 950);
      window.addDockWidget(Qt::LeftDockWidgetArea, dock(window, "playbackDock"));
      dock(window, "plotsDock")->hide();
      QVERIFY(QTest::qWaitFor([&] { return window.size() == QSize(1500, 950); }, 5000));
      QVERIFY(window.close());
    }
    MainWindow again(noDataset());
    again.show();
    QVERIFY(QTest::qWaitForWindowExposed(&again));
    QCOMPARE(again.size(), QSize(1500, 950));
    QCOMPARE(again.dockWidgetArea(dock(again, "playbackDock")), Qt::LeftDockWidgetArea);
    QVERIFY(dock(again, "plotsDock")->isHidden());
    QVERIFY(!dock(again, "datasetDock")->isHidden());
    QVERIFY(again.close());
  }

  void recentListPersists() {
    RecentDatasets::clear();
    const std::filesystem::path other = writeRoomLog(dataDir_.path(), "other");
    {
      MainWindow window(noDataset());
      window.show();
      window.openPath(qpath(log_));
      QVERIFY(waitForDataset(window, qpath(log_)));
      window.openPath(qpath(other));
      QVERIFY(waitForDataset(window, qpath(other)));
      QVERIFY(window.close());
    }
    // A new window (a restart of the program) lists them, newest first, and opens one
    // from the list.
    MainWindow window(noDataset());
    window.show();
    QListWidget* recent = window.datasetPanel()->recentList();
    QVERIFY(recent->count() >= 2);
    QCOMPARE(recent->item(0)->data(Qt::UserRole).toString(), qpath(other));
    QCOMPARE(recent->item(1)->data(Qt::UserRole).toString(), qpath(log_));
    emit recent->itemActivated(recent->item(1));
    QVERIFY(waitForDataset(window, qpath(log_)));
    QCOMPARE(RecentDatasets::load().first(), qpath(log_));
    // At most kMaxEntries, newest first, no duplicates.
    for (int i = 0; i < RecentDatasets::kMaxEntries + 3; ++i)
      RecentDatasets::add(QString("/data/log%1.clf").arg(i));
    RecentDatasets::add("/data/log5.clf");
    const QStringList list = RecentDatasets::load();
    QCOMPARE(list.size(), RecentDatasets::kMaxEntries);
    QCOMPARE(list.first(), QString("/data/log5.clf"));
    QCOMPARE(list.count("/data/log5.clf"), 1);
  }

  void openingAppliesThePresetAndBuildsOneRun() {
    MainWindow window(noDataset());
    window.show();
    QSignalSpy settingsSent(&window.session(), &SessionController::settingsRequested);
    window.openPath(qpath(log_));
    QVERIFY(waitForDataset(window, qpath(log_)));
    QTest::qWait(5 * SessionController::kRepaintMs);
    // One run, built with carmen.json: the GUI sent no settings back.
    QCOMPARE(window.session().runsStarted(), std::size_t(1));
    QCOMPARE(settingsSent.count(), 0);
    const SlamOptions carmen = loadSlamOptions(findPreset("carmen"));
    QCOMPARE(window.parametersPanel()->presetName(), QString("carmen.json"));
    QCOMPARE(window.settings().slam.filter.particles, carmen.filter.particles);
    QCOMPARE(window.datasetPanel()->decimationField()->value(), carmen.scan.beamStride);
    QCOMPARE(window.session().latestFrame()->primary->particles.size(), carmen.filter.particles);
    // An edit still restarts, once.
    auto* particles = qobject_cast<QSpinBox*>(window.parametersPanel()->field("filter.particles"));
    particles->setValue(17);
    QVERIFY(
        waitForFrame(window, [](const RunFrame& f) { return f.primary->particles.size() == 17; }));
    QCOMPARE(window.session().runsStarted(), std::size_t(2));
  }

  void relationsReachPlotsAndReport() {
    test::TempDir out;
    MainWindow window(noDataset());
    window.show();
    window.openPath(qpath(log_));
    QVERIFY(waitForDataset(window, qpath(log_)));
    QVERIFY(window.session().relations());
    QCOMPARE(window.session().relations()->size(), std::size_t(kScans - 10));
    QLabel* label = window.plotsPanel()->relationsLabel();
    QVERIFY(label->isVisible());
    QVERIFY(label->text().contains("room.relations"));
    QVERIFY(stepUpdates(window, 30));
    window.plotsPanel()->tabs()->setCurrentIndex(static_cast<int>(PlotKind::Error));
    QVERIFY(QTest::qWaitFor([&] { return label->text().contains("Particle filter"); }, kWaitMs));
    QSignalSpy reported(&window.session(), &SessionController::reportWritten);
    window.writeReport(qpath(out / "report.json"));
    QVERIFY(reported.wait(kWaitMs));
    QCOMPARE(reported.first().at(1).toString(), QString());
    const auto report = nlohmann::json::parse(readAll(out / "report.json"));
    const auto& relations = report["engines"][0]["scores"]["relations"];
    QVERIFY2(!relations.is_null(), "the GUI's report scores the relations");
    QVERIFY(relations.dump().find("translation") != std::string::npos);
  }

  void anyTwoEnginesCanBeCompared() {
    MainWindow window(noDataset());
    window.show();
    window.openPath(qpath(log_));
    QVERIFY(waitForDataset(window, qpath(log_)));
    QComboBox* primary = window.displayPanel()->primaryEngineBox();
    QComboBox* comparison = window.displayPanel()->comparisonEngineBox();
    // Every registered engine is offered (an engine added to slam appears here).
    for (const std::string& name : engineNames()) {
      QVERIFY(primary->findData(QString::fromStdString(name)) >= 0);
      QVERIFY(comparison->findData(QString::fromStdString(name)) >= 0);
    }
    // Dead reckoning as the main engine, the particle filter compared with it.
    primary->setCurrentIndex(primary->findData("dr"));
    comparison->setCurrentIndex(comparison->findData("pf"));
    QVERIFY(waitForFrame(window, [](const RunFrame& f) {
      return f.primary && f.primary->engine == "dr" && f.compared && f.compared->engine == "pf";
    }));
    QCOMPARE(window.settings().primaryEngine, std::string("dr"));
    QVERIFY(stepUpdates(window, 3));
    QCOMPARE(window.session().primaryHistory().engine, std::string("dr"));
    QCOMPARE(window.session().comparedHistory().engine, std::string("pf"));
    window.actions().sideBySide->setChecked(true);
    QCOMPARE(window.displayPanel()->layoutBox()->currentIndex(), 1);
    // No comparison: the main engine alone.
    primary->setCurrentIndex(primary->findData("pf"));
    comparison->setCurrentIndex(comparison->findData(QString()));
    QVERIFY(waitForFrame(window, [](const RunFrame& f) {
      return f.primary && f.primary->engine == "pf" && !f.compared;
    }));
    // Choosing the main engine as its own comparison is no comparison.
    comparison->setCurrentIndex(comparison->findData("pf"));
    QCOMPARE(window.displayPanel()->comparisonEngine(), QString());
  }

  // Issue 13: with rbpf shown, the N_eff axis is sized from rbpf's particles (it was
  // filter.particles, 100, for rbpf's 30) and the view thresholds from rbpf.mapping (the
  // rbpf map image's own; it was mapping.*).
  void rbpfShownUsesRbpfsOwnOptions() {
    MainWindow window(noDataset());
    window.show();
    window.openPath(qpath(log_));
    QVERIFY(waitForDataset(window, qpath(log_)));
    auto* occupied = qobject_cast<QDoubleSpinBox*>(
        window.parametersPanel()->field("rbpf.mapping.occupiedThreshold"));
    QVERIFY(occupied);
    occupied->setValue(0.8);  // restarts the run
    QComboBox* primary = window.displayPanel()->primaryEngineBox();
    QComboBox* comparison = window.displayPanel()->comparisonEngineBox();
    comparison->setCurrentIndex(comparison->findData(QString()));
    primary->setCurrentIndex(primary->findData("rbpf"));
    QVERIFY(waitForFrame(
        window, [](const RunFrame& f) { return f.primary && f.primary->engine == "rbpf"; }));
    QVERIFY(stepUpdates(window, 3));
    const SlamOptions& o = window.settings().slam;
    QVERIFY(o.rbpf.filter.particles != o.filter.particles);
    QVERIFY(QTest::qWaitFor([&] { return window.session().primaryHistory().particleCount > 0; },
                            kWaitMs));
    QCOMPARE(window.session().primaryHistory().particleCount, o.rbpf.filter.particles);
    QCOMPARE(o.rbpf.mapping.occupiedThreshold, 0.8);
    QCOMPARE(window.mapView()->sceneOptions().occupiedThreshold, 0.8);
    QCOMPARE(window.mapView()->sceneOptions().freeThreshold, o.rbpf.mapping.freeThreshold);
    QVERIFY(o.mapping.occupiedThreshold != 0.8);
  }

  void startsSideBySideWhenAsked() {
    StartupOptions o = noDataset();
    o.sideBySide = true;
    MainWindow window(o);
    QCOMPARE(window.mapView()->layout(), MapLayout::SideBySide);
    QVERIFY(window.actions().sideBySide->isChecked());
    QCOMPARE(window.displayPanel()->layoutBox()->currentIndex(), 1);
    MainWindow plain(noDataset());
    QCOMPARE(plain.mapView()->layout(), MapLayout::Overlay);
  }

  void fpsProbeMeasuresARun() {
    MainWindow window(noDataset());
    window.show();
    QVERIFY(QTest::qWaitForWindowExposed(&window));
    window.openPath(qpath(log_));
    QVERIFY(waitForDataset(window, qpath(log_)));
    auto* probe = new FpsProbe(window, 1.0, 0.2);
    QSignalSpy done(probe, &FpsProbe::finished);
    window.session().run();
    QVERIFY(done.wait(kWaitMs));
    const auto report = done.first().at(0).value<FpsReport>();
    QVERIFY(report.seconds >= 1.0);
    QVERIFY(report.frames > 0);  // the map repainted during the run (rate not asserted)
    QVERIFY(report.latencyMaxMs >= report.latencyMeanMs);
    QVERIFY(formatFpsReport(report).contains("map_fps: "));
  }

  void closingMidRunStopsTheThread() {
    auto* window = new MainWindow(noDataset());
    window->show();
    QVERIFY(QTest::qWaitForWindowExposed(window));
    window->openPath(qpath(log_));
    QVERIFY(waitForDataset(*window, qpath(log_)));
    window->playbackPanel()->speedBox()->setCurrentIndex(1);  // ×1: 20 s of log
    window->actions().runPause->trigger();
    QVERIFY(QTest::qWaitFor([&] { return window->session().running(); }, kWaitMs));
    QVERIFY(waitForFrame(*window, [](const RunFrame& f) { return f.done > 20; }));
    QVERIFY(window->session().latestFrame()->done < window->session().latestFrame()->total);
    const QThread* thread = window->session().thread();
    QVERIFY(thread->isRunning());
    QVERIFY(window->close());
    QVERIFY(window->session().threadFinished());
    delete window;
  }

  // A step runs in slices on the worker's event loop: pause ends it part way, and closing
  // during one stops the thread (the step used to loop without end once the close had
  // asked the run to stop: a sanitizer CI run of b2acd4b hung in ~MainWindow).
  void aLongStepAnswersPauseAndClose() {
    const auto odometry = writeOdometryLog(dataDir_.path(), 200000);
    auto* window = new MainWindow(noDataset());
    window->show();
    QVERIFY(QTest::qWaitForWindowExposed(window));
    window->openPath(qpath(odometry));
    QVERIFY(waitForDataset(*window, qpath(odometry)));
    QCOMPARE(window->settings().primaryEngine, std::string("dr"));
    window->session().stepOnce();
    window->session().pause();
    QVERIFY(waitForFrame(*window, [](const RunFrame& f) { return f.done > 0; }));
    QTest::qWait(500);  // a step that ignored the pause would go on (or reach the end)
    const std::size_t done = window->session().latestFrame()->done;
    QVERIFY2(done < window->session().latestFrame()->total, "the pause ended the step");
    QTest::qWait(500);
    QCOMPARE(window->session().latestFrame()->done, done);
    // Closing in the middle of the next step.
    window->session().stepOnce();
    QVERIFY(waitForFrame(*window, [&](const RunFrame& f) { return f.done > done; }));
    QVERIFY(window->session().latestFrame()->done < window->session().latestFrame()->total);
    QVERIFY(window->close());
    QVERIFY(window->session().threadFinished());
    delete window;
  }
};

QTEST_MAIN(TestMainWindow)
#include "test_main_window.moc"
