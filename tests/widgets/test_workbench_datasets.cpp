// Issue 15, what a new user meets on other datasets and screens (GL: runs under xvfb-run):
// a CARMEN log whose laser the filters cannot use (20 beams) opens with dead reckoning
// alone and a message saying why (io's checkLaserUsable, as `pfslam run`); the dead
// reckoning map (an unobserved grid) is not drawn as a grey square; the shared ucsd_pr2
// folder (no LiDAR) runs dead reckoning alone (skipped without ../shared/data); at
// 1024 × 700 the window fits the screen's area, the plots move under the map and every
// plot tab, the Error tab included, is reachable; at 2560 × 1440 the map and the plots
// share the width, Playback is only as tall as its controls and a fitted map is fitted
// again to the larger view.
#include <QtTest>

#include <QDockWidget>
#include <QMessageBox>
#include <QStyle>
#include <QTabBar>
#include <QTabWidget>

#include <fstream>

#include "bridge/vtk_view_widget.h"
#include "plots/plots_panel.h"
#include "support/room_log.h"
#include "support/temp_dir.h"
#include "support/test_data.h"
#include "support/workbench_window.h"
#include "workbench/main_window.h"
#include "workbench/map_view.h"
#include "workbench/session_controller.h"

using namespace pfslam;

namespace {

// A CARMEN log with a 20-beam laser (below the filters' 30 valid beams), 60 scans.
std::filesystem::path writeSparseLaserLog(const std::filesystem::path& dir) {
  const auto file = dir / "sparse.clf";
  std::ofstream log(file);
  log << "PARAM robot_front_laser_max 50.0 nohost 0\n";
  for (int i = 0; i < 60; ++i) {
    const double x = 0.05 * i, t = 100.0 + 0.1 * i;
    log << "ODOM " << x << " 0 0 0.5 0 0 " << t - 0.01 << " nohost " << t << '\n';
    log << "FLASER 20";
    for (int b = 0; b < 20; ++b) log << " 3.0";
    log << ' ' << x << " 0 0 " << x << " 0 0 " << t << " nohost " << t << '\n';
  }
  return file;
}

// Pixels of the unknown-cell grey (p = 0.5) in the view: a drawn, unobserved grid.
int unknownGreyPixels(const QImage& image) {
  int n = 0;
  for (int y = 0; y < image.height(); ++y)
    for (int x = 0; x < image.width(); ++x) {
      const QColor c = image.pixelColor(x, y);
      n += std::abs(c.red() - 128) < 6 && std::abs(c.green() - 128) < 6 &&
           std::abs(c.blue() - 128) < 6;
    }
  return n;
}

// The tab bar of a group of tabbed docks, found by the title of one of its tabs.
QTabBar* dockTabBar(QMainWindow& window, const QString& title) {
  for (QTabBar* bar : window.findChildren<QTabBar*>(Qt::FindDirectChildrenOnly))
    for (int i = 0; i < bar->count(); ++i)
      if (bar->tabText(i) == title) return bar;
  return nullptr;
}

}  // namespace

class TestWorkbenchDatasets : public QObject {
  Q_OBJECT
 public:
  static void initMain() { VtkViewWidget::setDefaultSurfaceFormat(); }

 private:
  test::TempDir settingsDir_, dataDir_, project_;

  void stepToEnd(MainWindow& window) {
    window.session().setSpeed(0.0);
    window.actions().runPause->trigger();
    QVERIFY(QTest::qWaitFor(
        [&] {
          const RunFramePtr f = window.session().latestFrame();
          return f && f->done == f->total;
        },
        test::kWorkbenchWaitMs));
    QTest::qWait(300);  // the grid's deferred upload (MapView::kGridRefreshMs)
  }

 private slots:
  void initTestCase() {
    test::useTestSettings(settingsDir_.path(), "workbench-datasets-test", project_.path());
  }

  void unusableLaserRunsDeadReckoningAndSaysWhy() {
    auto window = test::openWorkbench(writeSparseLaserLog(dataDir_.path()), {1400, 900});
    QVERIFY(window);
    QCOMPARE(window->settings().primaryEngine, std::string("dr"));
    QVERIFY(window->settings().comparison().empty());
    auto* box = window->findChild<QMessageBox*>("laserBox");
    QVERIFY(box);
    QVERIFY(box->isVisible());
    QVERIFY2(box->text().contains("20 valid beams") || box->text().contains("valid beams"),
             qPrintable(box->text()));
    box->accept();
    stepToEnd(*window);
    QCOMPARE(window->session().latestFrame()->primary->trajectory.size(), std::size_t{60});
  }

  void noLaserDrawsNoGreySquare() {
    // Odometry alone: dead reckoning's grid holds nothing and is not drawn.
    const auto file = dataDir_ / "odometry.clf";
    {
      std::ofstream log(file);
      for (int i = 0; i < 60; ++i) {
        const double t = 100.0 + 0.1 * i;
        log << "ODOM " << 0.05 * i << " 0 " << 0.01 * i << " 0.5 0 0 " << t << " nohost " << t
            << '\n';
      }
    }
    auto window = test::openWorkbench(file, {1400, 900});
    QVERIFY(window);
    QCOMPARE(window->settings().primaryEngine, std::string("dr"));
    stepToEnd(*window);
    QVERIFY(window->session().latestFrame()->primary->trajectory.size() > 10);
    const QImage view = window->mapView()->viewWidget()->grabImage();
    const int grey = unknownGreyPixels(view);
    QVERIFY2(
        grey < view.width() * view.height() / 100,
        qPrintable(
            QString("%1 unknown-grey pixels of %2").arg(grey).arg(view.width() * view.height())));
    test::saveScreen(*window, "05b_odometry_only.png");
  }

  void ucsdPr2RunsDeadReckoningAlone() {
    PFSLAM_DATA_FILE(folder, "ucsd_pr2");
    auto window = test::openWorkbench(folder, {1400, 900});
    QVERIFY(window);
    QCOMPARE(window->settings().primaryEngine, std::string("dr"));
    stepToEnd(*window);
    const RunFramePtr frame = window->session().latestFrame();
    QVERIFY(frame->primary->trajectory.size() > 100);
    const QImage view = window->mapView()->viewWidget()->grabImage();
    QVERIFY(unknownGreyPixels(view) < view.width() * view.height() / 100);
    test::saveScreen(*window, "05_ucsd_pr2_dr_only.png");
  }

  void largeScreenSharesSpaceBetweenMapAndPlots() {
    test::TempDir logDir;
    auto window = test::openWorkbench(test::writeRoomLog(logDir.path(), "room", 40), {1600, 1000});
    QVERIFY(window);
    stepToEnd(*window);
    window->actions().fit->trigger();
    QTest::qWait(100);
    window->resize(2560, 1440);
    QTest::qWait(400);
    QCOMPARE(window->size(), QSize(2560, 1440));
    auto* plots = window->findChild<QDockWidget*>("plotsDock");
    auto* playback = window->findChild<QDockWidget*>("playbackDock");
    QCOMPARE(window->dockWidgetArea(plots), Qt::RightDockWidgetArea);
    MapView* map = window->mapView();
    const QString sizes = QString("map %1 x %2, plots %3 x %4, playback %5 x %6 (needs %7)")
                              .arg(map->width())
                              .arg(map->height())
                              .arg(plots->width())
                              .arg(plots->height())
                              .arg(playback->width())
                              .arg(playback->height())
                              .arg(playback->sizeHint().height());
    // The map at least half the width, the plots a quarter; the old layout kept the
    // plots column at its first width (≈ 460 px, 18 %) and gave the rest to the map.
    QVERIFY2(map->width() >= window->width() / 2, qPrintable(sizes));
    QVERIFY2(plots->width() >= window->width() / 4, qPrintable(sizes));
    // Playback no taller than its controls need (it was a quarter of the column, mostly
    // empty); the plots take the rest of the column.
    QVERIFY2(playback->height() <= playback->sizeHint().height() + 24, qPrintable(sizes));
    QVERIFY2(plots->height() >= window->height() * 3 / 5, qPrintable(sizes));
    // The map fitted before the resize is fitted to the new view: the mapped part of the
    // room (every pixel that differs from the unknown cells' grey across the middle rows;
    // wider than tall, so its width bounds the fit) spans 90 % of the view's width,
    // centred (94 % measured; kept at the old scale it spanned 85 %); the rendered frame
    // is the view's size.
    test::saveScreen(*window, "09_2560x1440.png");
    VtkViewWidget* view = map->viewWidget();
    const QImage frame = view->grabImage();
    QCOMPARE(frame.size(), view->size() * view->devicePixelRatio());
    const int unknown = qGray(frame.pixel(2, frame.height() / 2));
    int left = frame.width(), right = -1;
    for (int y = frame.height() * 2 / 5; y < frame.height() * 3 / 5; ++y)
      for (int x = 0; x < frame.width(); ++x)
        if (std::abs(qGray(frame.pixel(x, y)) - unknown) > 40)
          left = std::min(left, x), right = std::max(right, x);
    const QString room = QString("mapped from x = %1 to %2 in a %3 px frame")
                             .arg(left)
                             .arg(right)
                             .arg(frame.width());
    QVERIFY2(right - left >= frame.width() * 9 / 10, qPrintable(room));
    QVERIFY2(std::abs((left + right) / 2 - frame.width() / 2) <= frame.width() / 20,
             qPrintable(room));
  }

  void smallScreenFitsWithEveryPlotTabReachable() {
    test::TempDir logDir;
    auto window = test::openWorkbench(test::writeRoomLog(logDir.path(), "room", 40), {1024, 700});
    QVERIFY(window);
    QTest::qWait(200);
    // The window's least size fits 1024 × 700 (docks scroll or re-flow instead).
    QVERIFY2(window->minimumSizeHint().height() <= 700 && window->minimumSizeHint().width() <= 1024,
             qPrintable(QString("minimum %1 x %2")
                            .arg(window->minimumSizeHint().width())
                            .arg(window->minimumSizeHint().height())));
    QCOMPARE(window->size(), QSize(1024, 700));
    if (const QScreen* screen = window->screen(); screen->availableGeometry().height() <= 700)
      QVERIFY(screen->availableGeometry().contains(window->frameGeometry()));
    // Plots and playback under the map, the plots wide enough for every tab.
    auto* plotsDock = window->findChild<QDockWidget*>("plotsDock");
    QCOMPARE(window->dockWidgetArea(plotsDock), Qt::BottomDockWidgetArea);
    QTabWidget* tabs = window->plotsPanel()->tabs();
    QTabBar* bar = tabs->tabBar();
    const int error = static_cast<int>(PlotKind::Error);
    QVERIFY(bar->isVisible());
    QVERIFY2(bar->rect().contains(bar->tabRect(error)),
             qPrintable(QString("Error tab at %1..%2 of a %3 px bar")
                            .arg(bar->tabRect(error).left())
                            .arg(bar->tabRect(error).right())
                            .arg(bar->width())));
    QTest::mouseClick(bar, Qt::LeftButton, {}, bar->tabRect(error).center());
    QCOMPARE(tabs->currentIndex(), error);
    QVERIFY2(
        window->plotsPanel()->viewWidget(PlotKind::Error)->height() >= 120,
        qPrintable(QString::number(window->plotsPanel()->viewWidget(PlotKind::Error)->height())));
    QVERIFY(window->mapView()->height() >= 200);
    test::saveScreen(*window, "08_1024x700.png");
    // The left column's dock tabs (Dataset, Parameters, Display, Runs) show their whole
    // titles: no tab is shorter along the bar than its title and the style's padding
    // (an elided "Paramet…" was).
    QTabBar* left = dockTabBar(*window, "Dataset");
    QVERIFY(left);
    QVERIFY(left->isVisible());
    const bool vertical =
        left->shape() == QTabBar::RoundedWest || left->shape() == QTabBar::RoundedEast ||
        left->shape() == QTabBar::TriangularWest || left->shape() == QTabBar::TriangularEast;
    const int padding = left->style()->pixelMetric(QStyle::PM_TabBarTabHSpace, nullptr, left);
    for (int i = 0; i < left->count(); ++i) {
      const QRect tab = left->tabRect(i);
      const int along = vertical ? tab.height() : tab.width();
      const int needed = left->fontMetrics().horizontalAdvance(left->tabText(i)) + padding;
      QVERIFY2(along >= needed && left->rect().contains(tab),
               qPrintable(QString("tab '%1': %2 px of the %3 its title needs, at %4,%5 in a "
                                  "%6 x %7 bar")
                              .arg(left->tabText(i))
                              .arg(along)
                              .arg(needed)
                              .arg(tab.x())
                              .arg(tab.y())
                              .arg(left->width())
                              .arg(left->height())));
    }
  }
};

QTEST_MAIN(TestWorkbenchDatasets)
#include "test_workbench_datasets.moc"
