// The real main window, driven as a user would (GL: runs under xvfb-run): open the demo,
// type a particle count, step, check what the views hold; the side-by-side layout;
// every export; a bad dataset path; closing in the middle of a run.
#include <QtTest>

#include <QAction>
#include <QApplication>
#include <QDoubleSpinBox>
#include <QLabel>
#include <QMessageBox>
#include <QSettings>
#include <QSignalSpy>
#include <QSpinBox>

#include <cstdio>
#include <fstream>
#include <sstream>

#include <vtkActor2DCollection.h>
#include <vtkGenericOpenGLRenderWindow.h>
#include <vtkPropCollection.h>
#include <vtkRenderWindow.h>
#include <vtkRenderer.h>
#include <vtkRendererCollection.h>
#include <nlohmann/json.hpp>

#include "bridge/vtk_view_widget.h"
#include "export/map_writer.h"
#include "io/tum_reader.h"
#include "panels/dataset_panel.h"
#include "panels/parameters_panel.h"
#include "support/temp_dir.h"
#include "workbench/main_window.h"
#include "workbench/map_view.h"
#include "workbench/session_controller.h"
#include "workbench/snapshot_history.h"

using namespace pfslam;

namespace {

constexpr int kWaitMs = 90000;  // the demo world is simulated on load

std::string readAll(const std::filesystem::path& file) {
  std::ifstream in(file, std::ios::binary);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

// Waits until the latest frame satisfies `ready`.
bool waitForFrame(MainWindow& window, const std::function<bool(const RunFrame&)>& ready) {
  return QTest::qWaitFor(
      [&] {
        const RunFramePtr f = window.session().latestFrame();
        return f && ready(*f);
      },
      kWaitMs);
}

// Opens the demo and waits for its first frame.
bool openDemo(MainWindow& window) {
  return waitForFrame(window, [](const RunFrame& f) { return f.primary && f.total > 0; });
}

// Number of pixels of `image` darker than `level` (occupied cells, trajectories).
int darkPixels(const QImage& image, const QRect& area, int level = 90) {
  int n = 0;
  for (int y = area.top(); y <= area.bottom(); ++y)
    for (int x = area.left(); x <= area.right(); ++x)
      if (qGray(image.pixel(x, y)) < level) ++n;
  return n;
}

// Steps until at least `updates` scan updates are done (each S press = one update).
bool stepUpdates(MainWindow& window, std::size_t updates) {
  for (std::size_t i = 0; i < updates; ++i) window.actions().step->trigger();
  return waitForFrame(
      window, [&](const RunFrame& f) { return f.primary && f.primary->scansProcessed >= updates; });
}

}  // namespace

class TestWorkbenchWindow : public QObject {
  Q_OBJECT
 public:
  // VTK needs its OpenGL surface format before the QApplication exists.
  static void initMain() { VtkViewWidget::setDefaultSurfaceFormat(); }

 private slots:
  void initTestCase() {
    QCoreApplication::setOrganizationName("pfslam-tests");
    QCoreApplication::setApplicationName("workbench-window-test");
    QSettings().clear();
  }

  void demoRunShowsTypedParticleCount() {
    MainWindow window;
    window.show();
    QVERIFY(QTest::qWaitForWindowExposed(&window));
    QVERIFY(openDemo(window));
    QVERIFY(!window.session().running());  // first launch: ready to run, not running
    auto* particles = qobject_cast<QSpinBox*>(window.parametersPanel()->field("filter.particles"));
    QVERIFY(particles);
    particles->setFocus();
    particles->selectAll();
    QTest::keyClicks(particles, "40");
    QTest::keyClick(particles, Qt::Key_Enter);
    QCOMPARE(window.settings().slam.filter.particles, std::size_t{40});
    // The restart with 40 particles arrives, then 5 scan updates.
    QVERIFY(
        waitForFrame(window, [](const RunFrame& f) { return f.primary->particles.size() == 40; }));
    QVERIFY(stepUpdates(window, 5));
    QTest::qWait(3 * SessionController::kRepaintMs);
    const RunFramePtr frame = window.mapView()->frame();
    QVERIFY(frame && frame->primary);
    QCOMPARE(frame->primary->particles.size(), std::size_t{40});
    QVERIFY(frame->primary->scansProcessed >= 5);
    QVERIFY(frame->primary->grid);
    // The scene holds the data: actors, bounds around the robot, dark map pixels.
    MapScene& scene = window.mapView()->primaryScene();
    QVERIFY(scene.renderer()->GetViewProps()->GetNumberOfItems() >= 5);
    const Bounds2 bounds = scene.dataBounds();
    QVERIFY(!bounds.empty());
    const Pose2 pose = frame->primary->bestPose;
    QVERIFY(pose.x >= bounds.xmin && pose.x <= bounds.xmax);
    QVERIFY(pose.y >= bounds.ymin && pose.y <= bounds.ymax);
    window.actions().fit->trigger();
    const QImage image = window.mapView()->viewWidget()->grabImage();
    QVERIFY(image.width() > 100);
    QVERIFY(darkPixels(image, image.rect()) > 50);  // walls mapped so far
  }

  void sideBySideShowsTwoMaps() {
    MainWindow window;
    window.show();
    QVERIFY(QTest::qWaitForWindowExposed(&window));
    QVERIFY(openDemo(window));
    QVERIFY(stepUpdates(window, 3));
    window.actions().sideBySide->setChecked(true);
    QCOMPARE(window.mapView()->layout(), MapLayout::SideBySide);
    QTest::qWait(3 * SessionController::kRepaintMs);
    auto* renderers = window.mapView()->viewWidget()->renderWindow()->GetRenderers();
    QCOMPARE(renderers->GetNumberOfItems(), 2);
    QVERIFY(!window.mapView()->primaryScene().dataBounds().empty());
    QVERIFY(!window.mapView()->comparedScene().dataBounds().empty());
    // Linked cameras: one camera object for both maps.
    QCOMPARE(window.mapView()->comparedScene().renderer()->GetActiveCamera(),
             window.mapView()->primaryScene().renderer()->GetActiveCamera());
    window.actions().fit->trigger();
    const QImage image = window.mapView()->viewWidget()->grabImage();
    const int half = image.width() / 2;
    QVERIFY(darkPixels(image, QRect(0, 0, half - 1, image.height())) > 50);
    QVERIFY(darkPixels(image, QRect(half, 0, image.width() - half, image.height())) > 50);
  }

  void exportsWriteCheckedFiles() {
    test::TempDir dir;
    MainWindow window;
    window.show();
    QVERIFY(QTest::qWaitForWindowExposed(&window));
    QVERIFY(openDemo(window));
    QVERIFY(stepUpdates(window, 4));
    QTest::qWait(3 * SessionController::kRepaintMs);
    const RunFramePtr frame = window.mapView()->frame();
    QVERIFY(frame && frame->primary && frame->primary->grid);

    FigureRequest png{FigureSource::MapView, FigureFormat::Png, 640, 480, 200.0, dir / "map.png"};
    window.writeFigure(png);
    QImage read(QString::fromStdString(png.target.string()));
    QCOMPARE(read.size(), QSize(640, 480));
    QCOMPARE(qRound(read.dotsPerMeterX() * 0.0254), 200);
    QVERIFY(darkPixels(read, read.rect()) > 50);

    FigureRequest svg{FigureSource::Neff, FigureFormat::Svg, 800, 600, 150.0, dir / "neff.svg"};
    window.writeFigure(svg);
    QVERIFY(readAll(svg.target).find("<svg") != std::string::npos);
    FigureRequest pdf{FigureSource::MapView, FigureFormat::Pdf, 800, 600, 150.0, dir / "map.pdf"};
    window.writeFigure(pdf);
    QVERIFY(readAll(pdf.target).rfind("%PDF", 0) == 0);
    FigureRequest weights{FigureSource::Weights, FigureFormat::Png, 400, 300, 96.0,
                          dir / "weights.png"};
    window.writeFigure(weights);
    QCOMPARE(QImage(QString::fromStdString(weights.target.string())).size(), QSize(400, 300));

    window.writeMapFiles(QString::fromStdString((dir / "grid.pgm").string()));
    const PgmImage pgm = readPgm(dir / "grid.pgm");
    QCOMPARE(pgm.width, frame->primary->grid->width);
    QCOMPARE(pgm.height, frame->primary->grid->height);
    const std::string yaml = readAll(dir / "grid.yaml");
    QVERIFY(yaml.find("grid.pgm") != std::string::npos);
    QVERIFY(yaml.find("occupied_thresh: 0.65") != std::string::npos);

    window.writeTrajectories(QString::fromStdString(dir.path().string()));
    // The names `pfslam run` writes (issue 15, defect 10).
    QCOMPARE(readTumTrajectory(dir / "trajectory_pf.tum").size(),
             frame->primary->trajectory.size());
    QCOMPARE(readTumTrajectory(dir / "trajectory_dr.tum").size(),
             frame->compared->trajectory.size());
    QVERIFY(!readTumTrajectory(dir / "truth.tum").empty());

    // Texture map: the demo's Kinect sees the floor every 2 s; step until the PF has a
    // texture, then the PNG has its size and observed (opaque) cells.
    for (std::size_t updates = 8; updates <= 200; updates += 8) {
      const RunFramePtr f = window.mapView()->frame();
      if (f && f->primary && f->primary->texture) break;
      QVERIFY(stepUpdates(window, updates));
      QTest::qWait(3 * SessionController::kRepaintMs);
    }
    const RunFramePtr textured = window.mapView()->frame();
    QVERIFY(textured && textured->primary && textured->primary->texture);
    window.writeTextureFile(QString::fromStdString((dir / "texture.png").string()));
    const QImage texture(QString::fromStdString((dir / "texture.png").string()));
    QCOMPARE(texture.width(), textured->primary->texture->colour.cols);
    QCOMPARE(texture.height(), textured->primary->texture->colour.rows);
    int opaque = 0;
    for (int y = 0; y < texture.height(); ++y)
      for (int x = 0; x < texture.width(); ++x) opaque += qAlpha(texture.pixel(x, y)) > 0 ? 1 : 0;
    QVERIFY(opaque > 100);

    QSignalSpy reported(&window.session(), &SessionController::reportWritten);
    window.writeReport(QString::fromStdString((dir / "report.json").string()));
    QVERIFY(reported.wait(kWaitMs));
    QCOMPARE(reported.first().at(1).toString(), QString());  // no error
    const auto report = nlohmann::json::parse(readAll(dir / "report.json"));
    QCOMPARE(report["dataset"]["format"].get<std::string>(), std::string("sim"));
    QCOMPARE(report["preset"].get<std::string>(), std::string("demo.json"));
    QCOMPARE(report["engines"][0]["engine"].get<std::string>(), std::string("pf"));
    QCOMPARE(report["engines"][0]["scanUpdates"].get<std::size_t>(),
             window.session().primaryHistory().entries.size());
    QVERIFY(report["engines"][0]["scores"].contains("groundTruth"));
  }

  void badPathShowsErrorAndKeepsRun() {
    MainWindow window;
    window.show();
    QVERIFY(QTest::qWaitForWindowExposed(&window));
    QVERIFY(openDemo(window));
    QVERIFY(stepUpdates(window, 2));
    const DatasetPtr before = window.session().dataset();
    const std::size_t doneBefore = window.session().latestFrame()->done;
    window.openPath("/nonexistent/pfslam/no-such-dataset.clf");
    QMessageBox* box = nullptr;
    QVERIFY(QTest::qWaitFor(
        [&] { return (box = window.findChild<QMessageBox*>("errorBox")) != nullptr; }, kWaitMs));
    QVERIFY(box->text().contains("no-such-dataset.clf"));
    box->close();  // auto-dismiss
    QCOMPARE(window.session().dataset(), before);
    QCOMPARE(window.session().latestFrame()->done, doneBefore);
    // Still usable: the run goes on.
    QVERIFY(stepUpdates(window, 3));
  }

  // A run start past the end of the dataset (the demo's scans end near 150 s): a message
  // naming the range and where the scans end, and the run in progress is kept. Before,
  // the run restarted with 0 events and finished at once, with no message.
  void startPastTheEndShowsErrorAndKeepsRun() {
    MainWindow window;
    window.show();
    QVERIFY(QTest::qWaitForWindowExposed(&window));
    QVERIFY(openDemo(window));
    QVERIFY(stepUpdates(window, 2));
    const std::size_t doneBefore = window.session().latestFrame()->done;
    window.datasetPanel()->timeBeginField()->setValue(50000.0);
    QMessageBox* box = nullptr;
    QVERIFY(QTest::qWaitFor(
        [&] { return (box = window.findChild<QMessageBox*>("errorBox")) != nullptr; }, kWaitMs));
    QVERIFY2(box->text().contains("time range 50000 to the end s"), qPrintable(box->text()));
    QVERIFY2(box->text().contains("holds none of the"), qPrintable(box->text()));
    QVERIFY2(box->text().contains("scans (they end at 1"), qPrintable(box->text()));
    box->close();
    QCOMPARE(window.session().latestFrame()->done, doneBefore);
    QVERIFY(stepUpdates(window, 3));  // the kept run still steps
  }

  void closingMidRunStopsTheThread() {
    auto* window = new MainWindow;
    window->show();
    QVERIFY(QTest::qWaitForWindowExposed(window));
    QVERIFY(openDemo(*window));
    window->actions().runPause->trigger();
    QVERIFY(QTest::qWaitFor([&] { return window->session().running(); }, kWaitMs));
    QVERIFY(waitForFrame(*window, [](const RunFrame& f) { return f.done > 50; }));
    // The view repaints while the run goes on; the rate is reported, not asserted
    // (speed belongs in benchmarks).
    const long long paintsBefore = window->mapView()->paintCount();
    const std::size_t doneBefore = window->session().latestFrame()->done;
    QElapsedTimer clock;
    clock.start();
    QTest::qWait(5000);
    const double seconds = clock.elapsed() / 1000.0;
    const long long paints = window->mapView()->paintCount() - paintsBefore;
    std::fprintf(stderr, "map view: %.1f frames/s over %.1f s of run (%.0f events/s)\n",
                 paints / seconds, seconds,
                 (window->session().latestFrame()->done - doneBefore) / seconds);
    QVERIFY(paints > 0);
    const QThread* thread = window->session().thread();
    QVERIFY(thread->isRunning());
    QVERIFY(window->close());
    QVERIFY(window->session().threadFinished());
    delete window;
  }
};

QTEST_MAIN(TestWorkbenchWindow)
#include "test_workbench_window.moc"
