// MainWindow's dock layout (issue 15, 1024 × 700 and 2560 × 1440): which area the
// Playback and Plots docks sit in (a column right of the map on wide windows, a row
// under it on narrow ones) and how the window's width and height are shared between
// the left column, the map and the plots. Sizes are logical pixels.
#include <QDockWidget>
#include <QResizeEvent>
#include <QShowEvent>
#include <QTabBar>

#include <algorithm>
#include <cmath>

#include "workbench/main_window.h"

namespace pfslam {

namespace {

// Whether `now` differs from `before` by more than `share` of its width or height.
bool largeChange(QSize before, QSize now, double share) {
  return std::abs(now.width() - before.width()) > share * before.width() ||
         std::abs(now.height() - before.height()) > share * before.height();
}

// The width the tabs of `dock`'s tab group need to show their whole titles (0 when
// the dock is not tabbed). Dock tab bars are the main window's direct children.
int tabTitlesWidth(const QMainWindow& window, const QDockWidget* dock) {
  for (const QTabBar* bar : window.findChildren<QTabBar*>(Qt::FindDirectChildrenOnly))
    for (int i = 0; i < bar->count(); ++i)
      if (bar->tabText(i) == dock->windowTitle()) return bar->sizeHint().width();
  return 0;
}

}  // namespace

void MainWindow::reflowDocks() {
  // Below kCompactWidth the right column would leave the map and the plots' tabs too
  // narrow: playback and plots move under the map (side by side), and back above it.
  auto* playback = findChild<QDockWidget*>("playbackDock");
  auto* plots = findChild<QDockWidget*>("plotsDock");
  if (!playback || !plots || playback->isFloating() || plots->isFloating()) return;
  const bool compact = width() < kCompactWidth;
  const Qt::DockWidgetArea wanted = compact ? Qt::BottomDockWidgetArea : Qt::RightDockWidgetArea;
  if (dockWidgetArea(plots) == wanted && dockWidgetArea(playback) == wanted) return;
  const Qt::DockWidgetArea from = compact ? Qt::RightDockWidgetArea : Qt::BottomDockWidgetArea;
  if (dockWidgetArea(plots) != from || dockWidgetArea(playback) != from) return;  // user's own
  addDockWidget(wanted, playback);
  splitDockWidget(playback, plots, compact ? Qt::Horizontal : Qt::Vertical);
  // The Sweeps dock stays a tab beside the plots.
  if (auto* sweeps = findChild<QDockWidget*>("sweepsDock"); sweeps && !sweeps->isFloating()) {
    tabifyDockWidget(plots, sweeps);
    plots->raise();
  }
  proportionDocks();
}

void MainWindow::proportionDocks() {
  auto* left = findChild<QDockWidget*>("datasetDock");
  auto* playback = findChild<QDockWidget*>("playbackDock");
  auto* plots = findChild<QDockWidget*>("plotsDock");
  if (!left || !playback || !plots) return;
  proportionedFor_ = size();
  const int w = width(), h = height();
  const bool column = dockWidgetArea(playback) == Qt::RightDockWidgetArea &&
                      dockWidgetArea(plots) == Qt::RightDockWidgetArea && !playback->isFloating();
  // In the column Playback's controls need their own height only (a taller dock was
  // empty space at 1440 px); side by side with the plots it takes the row's height.
  playback->setMaximumHeight(column ? playback->sizeHint().height() : QWIDGETSIZE_MAX);
  // The left column shows its tabs' whole titles (Dataset, Parameters, Display, Runs:
  // elided to "Paramet…" at 1024 px), up to 2/5 of the window.
  const int tabs = std::min(tabTitlesWidth(*this, left), 2 * w / 5);
  const bool leftDocked = !left->isFloating() && dockWidgetArea(left) == Qt::LeftDockWidgetArea;
  if (dockWidgetArea(plots) == Qt::BottomDockWidgetArea) {
    if (leftDocked) resizeDocks({left}, {std::max(kLeftMinWidth, tabs)}, Qt::Horizontal);
    resizeDocks({playback, plots}, {w / 3, 2 * w / 3}, Qt::Horizontal);
    resizeDocks({plots}, {h * 2 / 5}, Qt::Vertical);
    return;
  }
  const int leftWidth = std::max(tabs, std::clamp(static_cast<int>(std::lround(kLeftShare * w)),
                                                  kLeftMinWidth, kLeftMaxWidth));
  const int plotsWidth = static_cast<int>(std::lround(kPlotsShare * w));
  QList<QDockWidget*> docks;
  QList<int> widths;
  if (leftDocked) docks.append(left), widths.append(leftWidth);
  if (!plots->isFloating() && dockWidgetArea(plots) == Qt::RightDockWidgetArea)
    docks.append(plots), widths.append(plotsWidth);
  if (!docks.isEmpty()) resizeDocks(docks, widths, Qt::Horizontal);
  if (column) resizeDocks({playback, plots}, {playback->sizeHint().height(), h}, Qt::Vertical);
}

void MainWindow::resizeEvent(QResizeEvent* event) {
  QMainWindow::resizeEvent(event);
  reflowDocks();
  // Before the first show, showEvent() decides (a restored layout stays).
  if (!proportionedFor_.isEmpty() && largeChange(proportionedFor_, size(), kLargeResize))
    proportionDocks();
}

void MainWindow::showEvent(QShowEvent* event) {
  QMainWindow::showEvent(event);
  if (shown_) return;
  shown_ = true;
  // A saved layout is the user's: kept as restored until the next large resize.
  if (restoredDocks_)
    proportionedFor_ = size();
  else
    proportionDocks();
}

}  // namespace pfslam
