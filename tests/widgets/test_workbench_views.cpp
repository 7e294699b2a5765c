// The map view and plots as issue 15 asks (GL: runs under xvfb-run), on a small CARMEN
// log written by the test: Fit (F) side by side fits both maps to one camera and one
// scale; a new dataset is fitted on open; Follow keeps the robot in view; Space, S and R
// act while a number field has the focus (Enter commits the field); the plots draw up to
// the step the map shows (one time cursor) and a click on a plot seeks the run there;
// the cursor readout and the measure tool report metres in the map frame; "Scan k of N"
// counts the scans of the time range set.
#include <QtTest>

#include <QAction>
#include <QLabel>
#include <QMouseEvent>
#include <QSignalSpy>
#include <QSpinBox>
#include <QStatusBar>
#include <QTabWidget>

#include <vtkAxis.h>
#include <vtkCamera.h>
#include <vtkChartXY.h>
#include <vtkPlot.h>
#include <vtkRenderer.h>
#include <vtkTable.h>
#include <vtkVariant.h>

#include "bridge/vtk_view_widget.h"
#include "panels/dataset_panel.h"
#include "panels/parameters_panel.h"
#include "panels/playback_panel.h"
#include "plots/plots_panel.h"
#include "scene/charts.h"
#include "support/room_log.h"
#include "support/temp_dir.h"
#include "support/workbench_window.h"
#include "workbench/main_window.h"
#include "workbench/map_tools.h"
#include "workbench/map_view.h"
#include "workbench/session_controller.h"
#include "workbench/snapshot_history.h"

using namespace pfslam;

namespace {

// World point shown at the centre of `renderer`'s viewport.
std::pair<double, double> focal(vtkRenderer* renderer) {
  double f[3];
  renderer->GetActiveCamera()->GetFocalPoint(f);
  return {f[0], f[1]};
}

bool waitForFrame(MainWindow& window, const std::function<bool(const RunFrame&)>& ready) {
  return QTest::qWaitFor(
      [&] {
        const RunFramePtr f = window.session().latestFrame();
        return f && ready(*f);
      },
      test::kWorkbenchWaitMs);
}

// Waits until the shown frame stays the same for four repaint intervals: after a pause the
// worker's last frame can still be waiting in the session's coalescing timer
// (SessionController::kRepaintMs), so the frame shown right then may be one step behind.
bool waitForSettledFrame(MainWindow& window) {
  return QTest::qWaitFor(
      [&] {
        const RunFramePtr before = window.session().latestFrame();
        QTest::qWait(4 * SessionController::kRepaintMs);
        return before && window.session().latestFrame() == before;
      },
      test::kWorkbenchWaitMs);
}

bool stepUpdates(MainWindow& window, std::size_t updates) {
  for (std::size_t i = 0; i < updates; ++i) window.actions().step->trigger();
  return waitForFrame(
      window, [&](const RunFrame& f) { return f.primary && f.primary->scansProcessed >= updates; });
}

}  // namespace

class TestWorkbenchViews : public QObject {
  Q_OBJECT
 public:
  static void initMain() { VtkViewWidget::setDefaultSurfaceFormat(); }

 private:
  test::TempDir settingsDir_;
  test::TempDir dataDir_;
  std::filesystem::path log_;

  std::unique_ptr<MainWindow> openWindow() {
    auto window = test::openWorkbench(log_, {1400, 900});
    if (window) window->session().setSpeed(0.0);
    return window;
  }

 private slots:
  void initTestCase() {
    test::useTestSettings(settingsDir_.path(), "workbench-views-test");
    log_ = test::writeRoomLog(dataDir_.path(), "room", 120);
  }

  void fitSideBySideFitsBothMapsAlike() {
    auto window = openWindow();
    QVERIFY(window);
    QVERIFY(stepUpdates(*window, 20));
    window->actions().sideBySide->setChecked(true);
    MapView* map = window->mapView();
    // Pan away, then F: both maps show the same place at the same scale, in one frame.
    map->camera()->SetFocalPoint(40.0, 40.0, 0.0);
    window->actions().fit->trigger();
    // The first frame after F already shows both maps fitted: the mapped room (every
    // pixel that differs from the unknown cells' grey between the legends at the top and
    // the colour bar at the bottom) has the same place and size in both halves, to a few
    // pixels. (Counting dark wall pixels compared what is drawn over the walls, scan end
    // points and particles, more than the fit.)
    const QImage frame = map->viewWidget()->grabImage();
    const int half = frame.width() / 2;
    auto roomIn = [&](int x0, int x1) {
      const int unknown = qGray(frame.pixel(x0 + 2, frame.height() / 4));
      QRect box;
      for (int yy = frame.height() / 4; yy < frame.height() * 4 / 5; ++yy)
        for (int xx = x0; xx < x1; ++xx)
          if (std::abs(qGray(frame.pixel(xx, yy)) - unknown) > 40) box |= QRect(xx - x0, yy, 1, 1);
      return box;
    };
    const QRect leftRoom = roomIn(0, half), rightRoom = roomIn(half, frame.width());
    const QString boxes = QString("room left %1,%2 %3x%4, right %5,%6 %7x%8")
                              .arg(leftRoom.x())
                              .arg(leftRoom.y())
                              .arg(leftRoom.width())
                              .arg(leftRoom.height())
                              .arg(rightRoom.x())
                              .arg(rightRoom.y())
                              .arg(rightRoom.width())
                              .arg(rightRoom.height());
    QVERIFY2(rightRoom.width() > half / 4 && rightRoom.height() > 50, qPrintable(boxes));
    const int tolerance = std::max(4, half / 50);
    QVERIFY2(std::abs(leftRoom.left() - rightRoom.left()) <= tolerance &&
                 std::abs(leftRoom.right() - rightRoom.right()) <= tolerance &&
                 std::abs(leftRoom.top() - rightRoom.top()) <= tolerance &&
                 std::abs(leftRoom.bottom() - rightRoom.bottom()) <= tolerance,
             qPrintable(boxes));
    vtkRenderer* left = map->comparedScene().renderer();
    vtkRenderer* right = map->primaryScene().renderer();
    QCOMPARE(left->GetActiveCamera(), right->GetActiveCamera());
    const auto [x, y] = focal(right);
    QVERIFY2(std::abs(x - 40.0) > 1.0, "the fit moved the camera back to the data");
    // The fit covers both maps' data: the room's walls, 10 m × 6 m.
    const Bounds2 b = map->primaryScene().dataBounds();
    QVERIFY(x > b.xmin && x < b.xmax && y > b.ymin && y < b.ymax);
    // Rendered again without a change: the camera stays (no map fits to other bounds).
    const double scale = right->GetActiveCamera()->GetParallelScale();
    map->viewWidget()->grabImage();
    QCOMPARE(right->GetActiveCamera()->GetParallelScale(), scale);
    QCOMPARE(focal(right), (std::pair{x, y}));
  }

  void newDatasetIsFittedOnOpenAndFollowKeepsTheRobotInView() {
    auto window = openWindow();
    QVERIFY(window);
    QVERIFY(stepUpdates(*window, 2));
    MapView* map = window->mapView();
    map->viewWidget()->grabImage();
    const Bounds2 b = map->primaryScene().dataBounds();
    QVERIFY(!b.empty());
    auto [x, y] = focal(map->primaryScene().renderer());
    QVERIFY2(x >= b.xmin && x <= b.xmax && y >= b.ymin && y <= b.ymax,
             "the view is fitted to the first data of the new dataset");
    // Zoom in far and pan away: with Follow on, the next frames re-centre on the robot.
    vtkCamera* camera = map->camera();
    camera->SetParallelScale(0.5);
    camera->SetFocalPoint(b.xmin, b.ymin, 0.0);
    double p[3];
    camera->GetPosition(p);
    camera->SetPosition(b.xmin, b.ymin, p[2]);
    QVERIFY(window->actions().follow->isCheckable());
    window->actions().follow->setChecked(true);
    QVERIFY(map->follows());
    QVERIFY(stepUpdates(*window, 6));
    QTest::qWait(4 * SessionController::kRepaintMs);
    const Pose2 robot = map->frame()->primary->bestPose;
    std::tie(x, y) = focal(map->primaryScene().renderer());
    QVERIFY2(std::hypot(robot.x - x, robot.y - y) < 0.5,
             qPrintable(QString("robot (%1, %2), view centre (%3, %4)")
                            .arg(robot.x)
                            .arg(robot.y)
                            .arg(x)
                            .arg(y)));
    QCOMPARE(camera->GetParallelScale(), 0.5);  // the zoom stays
  }

  void oneKeyShortcutsActWhileANumberFieldHasFocus() {
    auto window = openWindow();
    QVERIFY(window);
    auto* particles = qobject_cast<QSpinBox*>(window->parametersPanel()->field("filter.particles"));
    QVERIFY(particles);
    // Shortcuts act in the active window (a window manager would activate it).
    QVERIFY(test::activateWindow(*window));
    particles->setFocus();
    const int before = particles->value();
    QSignalSpy running(&window->session(), &SessionController::runningChanged);
    QTest::keyClick(particles, Qt::Key_Space);
    QVERIFY(running.wait(10000));
    QCOMPARE(running.last().at(0).toBool(), true);  // Space ran the run
    QCOMPARE(particles->value(), before);           // and did not edit the field
    QTest::keyClick(particles, Qt::Key_Space);
    QVERIFY(QTest::qWaitFor([&] { return !window->session().running(); }, 10000));
    QVERIFY(waitForSettledFrame(*window));
    // S steps one scan update from the field.
    const std::size_t scans = window->session().latestFrame()->primary->scansProcessed;
    QTest::keyClick(particles, Qt::Key_S);
    QVERIFY(waitForFrame(*window, [&](const RunFrame& f) {
      return f.primary && f.primary->scansProcessed == scans + 1;
    }));
    // Digits still edit the field; Enter commits the value (one restart with it).
    particles->selectAll();
    QTest::keyClicks(particles, "35");
    QTest::keyClick(particles, Qt::Key_Enter);
    QCOMPARE(window->settings().slam.filter.particles, std::size_t{35});
  }

  void plotsFollowTheMapAndAClickSeeks() {
    auto window = openWindow();
    QVERIFY(window);
    PlotsPanel* plots = window->plotsPanel();
    plots->tabs()->setCurrentIndex(static_cast<int>(PlotKind::Neff));
    QVERIFY(stepUpdates(*window, 40));
    QTest::qWait(3 * PlotsPanel::kRefreshMs);
    // The N_eff chart ends at the step the map shows, where the cursor line is.
    ChartFigure& neff = plots->figure(PlotKind::Neff);
    const RunFramePtr shown = window->mapView()->frame();
    QVERIFY(shown);
    QCOMPARE(neff.timeCursor(), shown->t);
    vtkTable* line = neff.chart()->GetPlot(0)->GetInput();
    const double lastX = line->GetValue(line->GetNumberOfRows() - 1, 0).ToDouble();
    QVERIFY(lastX <= shown->t - neff.timeOrigin() + 1e-9);
    QVERIFY(lastX >= shown->t - neff.timeOrigin() - 0.5);  // within a few scans of the map
    // A click a quarter of the way along the time axis shows the recorded step there.
    VtkViewWidget* view = plots->viewWidget(PlotKind::Neff);
    view->grabImage();
    vtkAxis* axis = neff.chart()->GetAxis(vtkAxis::BOTTOM);
    const double dpr = view->devicePixelRatioF();
    const double px = axis->GetPoint1()[0] + 0.25 * (axis->GetPoint2()[0] - axis->GetPoint1()[0]);
    const double target = neff.timeAt(px);
    QSignalSpy scrubbed(window->playbackPanel(), &PlaybackPanel::scrubbed);
    QTest::mouseClick(view, Qt::LeftButton, Qt::NoModifier,
                      QPoint(qRound(px / dpr), view->height() / 2));
    QCOMPARE(scrubbed.count(), 1);
    const RunFramePtr seeked = window->mapView()->frame();
    QVERIFY(seeked && seeked->t <= target + 1e-9);
    QVERIFY(seeked->t < shown->t);
    QVERIFY(!window->playbackPanel()->followsLive());
    // The cursor moved with it: every time chart now ends at the seeked step.
    QCOMPARE(neff.timeCursor(), seeked->t);
  }

  void scanCountIsThatOfTheTimeRange() {
    auto window = openWindow();
    QVERIFY(window);
    QLabel* step = window->playbackPanel()->stepLabel();
    QVERIFY(stepUpdates(*window, 1));
    QVERIFY2(step->text().contains("of 120 "), qPrintable(step->text()));
    // From 2 s to 5 s after the first time stamp (999.99 s, the first odometry record):
    // the scans at 1000.0 + 0.1 i s for i = 20 … 49, 30 of the log's 120.
    DatasetPanel* dataset = window->datasetPanel();
    dataset->timeBeginField()->setValue(2.0);
    dataset->timeEndField()->setValue(5.0);
    window->actions().runPause->trigger();
    QVERIFY(waitForFrame(*window, [](const RunFrame& f) {
      return f.tBegin > 1001.9 && f.total > 0 && f.done == f.total;
    }));
    QTest::qWait(2 * SessionController::kRepaintMs);
    QVERIFY2(step->text().startsWith("Scan ") && step->text().contains(" of 30 "),
             qPrintable(step->text()));
  }

  void cursorReadoutAndMeasureToolInMetres() {
    auto window = openWindow();
    QVERIFY(window);
    QVERIFY(stepUpdates(*window, 5));
    VtkViewWidget* view = window->mapView()->viewWidget();
    view->grabImage();
    auto send = [&](QEvent::Type type, QPointF pos, Qt::MouseButton button,
                    Qt::MouseButtons buttons) {
      QMouseEvent e(type, pos, view->mapToGlobal(pos), button, buttons, Qt::NoModifier);
      QApplication::sendEvent(view, &e);
    };
    // The readout: the world point under the pointer, as the camera maps it.
    const QPointF a(view->width() * 0.3, view->height() * 0.6);
    const QPointF b(view->width() * 0.7, view->height() * 0.3);
    double ax = 0, ay = 0, bx = 0, by = 0;
    QVERIFY(view->worldAt(a, ax, ay) && view->worldAt(b, bx, by));
    send(QEvent::MouseMove, a, Qt::NoButton, Qt::NoButton);
    QCOMPARE(window->cursorLabel()->text(),
             QString("x %1 m, y %2 m").arg(ax, 0, 'f', 2).arg(ay, 0, 'f', 2));
    // The view's own camera: the point under the centre is the focal point.
    double cx = 0, cy = 0;
    QVERIFY(view->worldAt(QPointF(view->width() / 2.0, view->height() / 2.0), cx, cy));
    double f[3];
    window->mapView()->camera()->GetFocalPoint(f);
    const double metresPerPixel = 2.0 * window->mapView()->camera()->GetParallelScale() /
                                  (view->height() * view->devicePixelRatioF());
    QVERIFY(std::hypot(cx - f[0], cy - f[1]) <= 1.5 * metresPerPixel * view->devicePixelRatioF());
    QVERIFY(bx > ax && by > ay);  // x to the right, y up
    // Measure: a drag reports length and direction, and does not pan.
    window->actions().measure->setChecked(true);
    QSignalSpy measured(window->mapView()->tools(), &MapTools::measured);
    window->mapView()->camera()->GetFocalPoint(f);
    send(QEvent::MouseButtonPress, a, Qt::LeftButton, Qt::LeftButton);
    send(QEvent::MouseMove, (a + b) / 2, Qt::NoButton, Qt::LeftButton);
    send(QEvent::MouseMove, b, Qt::NoButton, Qt::LeftButton);
    send(QEvent::MouseButtonRelease, b, Qt::LeftButton, Qt::NoButton);
    QCOMPARE(measured.count(), 1);
    const Measurement m = window->mapView()->tools()->measurement().value();
    QVERIFY(std::abs(m.length() - std::hypot(bx - ax, by - ay)) < 1e-6);
    QVERIFY(std::abs(m.angleDegrees() - std::atan2(by - ay, bx - ax) * 180.0 / M_PI) < 1e-6);
    double g[3];
    window->mapView()->camera()->GetFocalPoint(g);
    QCOMPARE(g[0], f[0]);
    QCOMPARE(g[1], f[1]);
    QVERIFY(window->statusBar()->currentMessage().contains(QString::number(m.length(), 'f', 3)));
    // Off again: a drag pans as before.
    window->actions().measure->setChecked(false);
    send(QEvent::MouseButtonPress, a, Qt::LeftButton, Qt::LeftButton);
    send(QEvent::MouseMove, b, Qt::NoButton, Qt::LeftButton);
    send(QEvent::MouseButtonRelease, b, Qt::LeftButton, Qt::NoButton);
    window->mapView()->camera()->GetFocalPoint(g);
    QVERIFY(std::abs(g[0] - f[0]) > 1e-6);
  }
};

QTEST_MAIN(TestWorkbenchViews)
#include "test_workbench_views.moc"
