// Issue 15, defect 1, as a user meets it (GL: runs under xvfb-run; also under ASan): a
// finished run → File → Export figure "Map view (as shown)" → Restart → Run → export,
// five times. Each export renders its own scene in its own offscreen window; the map
// view must keep rendering the same pixels (the run is seeded: every run ends in the
// same state) and each exported figure must show the map.
#include <QtTest>

#include <QAction>
#include <QSettings>
#include <QSignalSpy>

#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include "bridge/vtk_view_widget.h"
#include "support/room_log.h"
#include "support/temp_dir.h"
#include "workbench/main_window.h"
#include "workbench/map_view.h"
#include "workbench/session_controller.h"

using namespace pfslam;

namespace {

constexpr int kWaitMs = 120000;  // generous: the suite also runs under ASan

// Mean absolute grey-level difference of two frames (255 when the sizes differ).
double meanDifference(const QImage& a, const QImage& b) {
  if (a.size() != b.size() || a.isNull()) return 255.0;
  double sum = 0.0;
  for (int y = 0; y < a.height(); ++y)
    for (int x = 0; x < a.width(); ++x)
      sum += std::abs(qGray(a.pixel(x, y)) - qGray(b.pixel(x, y)));
  return sum / (static_cast<double>(a.width()) * a.height());
}

// Fraction of pixels darker than mid-grey (walls, trajectories) of an RGB image.
double darkFraction(const cv::Mat& bgr) {
  cv::Mat grey;
  cv::cvtColor(bgr, grey, cv::COLOR_BGR2GRAY);
  return cv::countNonZero(grey < 90) / static_cast<double>(grey.total());
}

}  // namespace

class TestExportRestart : public QObject {
  Q_OBJECT
 public:
  static void initMain() { VtkViewWidget::setDefaultSurfaceFormat(); }

 private slots:
  void initTestCase() {
    QCoreApplication::setOrganizationName("pfslam-tests");
    QCoreApplication::setApplicationName("export-restart-test");
    QSettings().clear();
  }

  void exportRestartRunExportFiveTimes() {
    test::TempDir dir;
    const auto log = test::writeRoomLog(dir.path(), "room", 80);
    StartupOptions startup;
    startup.path = QString::fromStdString(log.string());
    MainWindow window(startup);
    window.resize(1280, 800);
    window.show();
    QVERIFY(QTest::qWaitForWindowExposed(&window));
    QVERIFY(QTest::qWaitFor([&] { return window.session().latestFrame() != nullptr; }, kWaitMs));
    window.session().setSpeed(0.0);  // as fast as possible
    QSignalSpy finished(&window.session(), &SessionController::runFinished);
    // Runs to the end and waits until the view shows the run's last frame in full: the
    // view's own frame is the last event and its grid upload is not deferred (a frame
    // that arrives while the run streams shows its grid up to kGridRefreshMs later).
    auto runToEnd = [&] {
      const int before = finished.count();
      window.actions().runPause->trigger();
      return QTest::qWaitFor([&] { return finished.count() > before; }, kWaitMs) &&
             QTest::qWaitFor(
                 [&] {
                   const RunFramePtr f = window.mapView()->frame();
                   return f && f->done == f->total && !window.mapView()->gridPending();
                 },
                 kWaitMs);
    };
    // grabImage renders the scenes as they are now.
    auto shown = [&] { return window.mapView()->viewWidget()->grabImage(); };
    QVERIFY(runToEnd());
    const QImage reference = shown();
    QVERIFY(!reference.isNull());
    for (int cycle = 0; cycle < 5; ++cycle) {
      FigureRequest request;
      request.source = FigureSource::MapView;
      request.width = 800;
      request.height = 600;
      request.target = dir / ("map_" + std::to_string(cycle) + ".png");
      window.writeFigure(request);
      const cv::Mat figure = cv::imread(request.target.string());
      QCOMPARE(figure.cols, 800);
      QVERIFY2(darkFraction(figure) > 0.002, "the exported figure shows the walls");
      // The view right after the export, then after restart → run to the end.
      const QImage afterExport = shown();
      QVERIFY2(meanDifference(afterExport, reference) < 1.0,
               qPrintable(QString("cycle %1: view after the export (%2 grey levels, %3x%4 vs "
                                  "%5x%6)")
                              .arg(cycle)
                              .arg(meanDifference(afterExport, reference))
                              .arg(afterExport.width())
                              .arg(afterExport.height())
                              .arg(reference.width())
                              .arg(reference.height())));
      window.actions().restart->trigger();
      // The view itself must have taken the restarted run (the session's latest frame can
      // be ahead of it), or the end-of-run wait below could pass on the old run's frame.
      QVERIFY(QTest::qWaitFor(
          [&] {
            const RunFramePtr f = window.mapView()->frame();
            return f && f->done < f->total;
          },
          kWaitMs));
      QVERIFY(runToEnd());
      QVERIFY2(meanDifference(shown(), reference) < 1.0,
               qPrintable(QString("cycle %1: view after restart and run").arg(cycle)));
    }
  }
};

QTEST_MAIN(TestExportRestart)
#include "test_export_restart.moc"
