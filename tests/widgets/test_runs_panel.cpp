// Issue 15, run history and A/B (GL: runs under xvfb-run), on the room log the GUI tests
// write: every run that reaches its end is listed in the Runs dock and saved to the
// project folder (run.json + TUM + thumbnail); two runs chosen as A and B are drawn on
// the map (legend entries, their trajectories' pixels) and in the Error plot (one line
// per run and engine), with their scores side by side; a run's parameters go back into
// the Parameters panel; a new window on the same project lists the same runs.
#include <QtTest>

#include <QComboBox>
#include <QPushButton>
#include <QSettings>
#include <QSpinBox>
#include <QTableWidget>

#include <vtkChartXY.h>
#include <vtkPlot.h>

#include "bridge/vtk_view_widget.h"
#include "panels/parameters_panel.h"
#include "panels/runs_panel.h"
#include "plots/plots_panel.h"
#include "runs/run_store.h"
#include "scene/charts.h"
#include "scene/engine_labels.h"
#include "support/room_log.h"
#include "support/temp_dir.h"
#include "support/workbench_window.h"
#include "workbench/main_window.h"
#include "workbench/map_view.h"
#include "workbench/session_controller.h"

using namespace pfslam;

namespace {

int colourPixels(const QImage& image, const Rgb& colour) {
  int n = 0;
  for (int y = 0; y < image.height(); ++y)
    for (int x = 0; x < image.width(); ++x) {
      const QColor c = image.pixelColor(x, y);
      n += std::abs(c.red() - 255 * colour[0]) + std::abs(c.green() - 255 * colour[1]) +
               std::abs(c.blue() - 255 * colour[2]) <
           40;
    }
  return n;
}

}  // namespace

class TestRunsPanel : public QObject {
  Q_OBJECT
 public:
  static void initMain() { VtkViewWidget::setDefaultSurfaceFormat(); }

 private:
  test::TempDir settingsDir_, dataDir_, project_;
  std::filesystem::path log_;

  std::unique_ptr<MainWindow> openWindow() { return test::openWorkbench(log_, {1600, 1000}); }

  bool runToEnd(MainWindow& window, std::size_t runsWanted) {
    window.actions().runPause->trigger();
    return QTest::qWaitFor([&] { return window.runsPanel()->runs().size() >= runsWanted; },
                           test::kWorkbenchWaitMs);
  }

 private slots:
  void initTestCase() {
    test::useTestSettings(settingsDir_.path(), "runs-panel-test", project_.path());
    log_ = test::writeRoomLog(dataDir_.path(), "room", 100);
  }

  void finishedRunsAreKeptComparedAndReapplied() {
    auto window = openWindow();
    QVERIFY(window);
    RunsPanel* runs = window->runsPanel();
    QCOMPARE(runs->projectDir(), QString::fromStdString(project_.path().string()));
    QVERIFY(runs->runs().empty());
    QVERIFY(runToEnd(*window, 1));
    // Second run: another seed and particle count (the run restarts with the edit).
    qobject_cast<QSpinBox*>(window->parametersPanel()->field("seed"))->setValue(5);
    qobject_cast<QSpinBox*>(window->parametersPanel()->field("filter.particles"))->setValue(12);
    // The restart clears the frame before the new run posts its first one: null is "not yet".
    QVERIFY(QTest::qWaitFor(
        [&] {
          const auto frame = window->session().latestFrame();
          return frame && frame->done == 0;
        },
        test::kWorkbenchWaitMs));
    QVERIFY(runToEnd(*window, 2));
    QCOMPARE(runs->runs().size(), std::size_t{2});
    const RunRecordPtr first = runs->runs()[0], second = runs->runs()[1];
    QCOMPARE(first->seed, std::uint64_t{1});
    QCOMPARE(second->seed, std::uint64_t{5});
    QCOMPARE(second->parameters.at("filter").at("particles").get<int>(), 12);
    QCOMPARE(runs->table()->rowCount(), 2);
    // On disk: the run folders with their files.
    for (const RunRecordPtr& r : {first, second}) {
      const auto folder = runFolder(project_.path(), r->id);
      for (const char* file :
           {"run.json", "trajectory_pf.tum", "trajectory_dr.tum", "thumbnail.png"})
        QVERIFY2(std::filesystem::exists(folder / file), (folder / file).c_str());
      QCOMPARE(r->engines.size(), std::size_t{2});
      QCOMPARE(r->engines[0].trajectory.size(), std::size_t{100});
      QCOMPARE(r->engines[0].error.kind, std::string("relations"));
    }

    // A/B: the map's legend lists both runs and their trajectories are drawn; the Error
    // plot has one line per run and engine.
    MapView* map = window->mapView();
    const QImage before = map->viewWidget()->grabImage();
    const int aBefore = colourPixels(before, runOverlayColour(false, 0));
    runs->setA(0);
    runs->setB(1);
    QCOMPARE(runs->runA(), first);
    QCOMPARE(runs->runB(), second);
    const QImage after = map->viewWidget()->grabImage();
    const int aAfter = colourPixels(after, runOverlayColour(false, 0)),
              bAfter = colourPixels(after, runOverlayColour(true, 0));
    QVERIFY2(
        aAfter > aBefore + 100 && bAfter > 100,
        qPrintable(QString("A pixels %1 -> %2, B pixels %3").arg(aBefore).arg(aAfter).arg(bAfter)));
    PlotsPanel* plots = window->plotsPanel();
    plots->tabs()->setCurrentIndex(static_cast<int>(PlotKind::Error));
    plots->rebuild(PlotKind::Error);
    vtkChartXY* chart = plots->figure(PlotKind::Error).chart();
    QStringList labels;
    for (vtkIdType i = 0; i < chart->GetNumberOfPlots(); ++i)
      if (chart->GetPlot(i)->GetLegendVisibility())
        labels << QString::fromStdString(chart->GetPlot(i)->GetLabel());
    QCOMPARE(labels, (QStringList{"A: Particle filter, seed 1", "A: Dead reckoning, seed 1",
                                  "B: Particle filter, seed 5", "B: Dead reckoning, seed 5"}));
    // Scores side by side: A, B and B − A of the primary engine's relations error.
    QTableWidget* scores = runs->scoresTable();
    int row = -1;
    for (int r = 0; r < scores->rowCount(); ++r)
      if (scores->verticalHeaderItem(r)->text() == "pf: relations error, mean (m)") row = r;
    QVERIFY(row >= 0);
    const double a = first->score(0, "relations/translationM/mean"),
                 b = second->score(0, "relations/translationM/mean");
    QCOMPARE(scores->item(row, 0)->text(), QString::number(a, 'f', 4));
    QCOMPARE(scores->item(row, 1)->text(), QString::number(b, 'f', 4));
    QCOMPARE(scores->item(row, 2)->text(), QString::number(b - a, 'f', 4));
    window->plotsPanel()->errorAxesBox()->setCurrentIndex(static_cast<int>(ErrorAxes::PerSeries));
    test::saveScreen(*window, "06_two_runs_ab.png");
    // The exported map figure shows A and B too (legend beside the map).
    const char* screens = std::getenv("PFSLAM_SCREENS_DIR");
    const std::filesystem::path figure =
        (screens ? std::filesystem::path(screens) : dataDir_.path()) / "06b_ab_map_figure.png";
    window->writeFigure({FigureSource::MapView, FigureFormat::Png, 1600, 1200, 150.0, figure});
    const QImage exported(QString::fromStdString(figure.string()));
    QCOMPARE(exported.size(), QSize(1600, 1200));
    QVERIFY(colourPixels(exported, runOverlayColour(true, 0)) > 100);  // B's line and legend

    // Re-apply run A's parameters: the form shows its seed and particles, the run restarts.
    const std::size_t started = window->session().runsStarted();
    runs->table()->selectRow(0);
    runs->applyButton()->click();
    QCOMPARE(window->parametersPanel()->options().seed, std::uint64_t{1});
    QCOMPARE(window->parametersPanel()->options().filter.particles,
             first->parameters.at("filter").at("particles").get<std::size_t>());
    QVERIFY(QTest::qWaitFor([&] { return window->session().runsStarted() > started; },
                            test::kWorkbenchWaitMs));
    // Clearing A and B removes them from the map and the plot.
    runs->setA(-1);
    runs->setB(-1);
    QVERIFY(colourPixels(map->viewWidget()->grabImage(), runOverlayColour(true, 0)) < 20);
  }

  void aNewWindowListsTheProjectsRuns() {
    auto window = openWindow();
    QVERIFY(window);
    QCOMPARE(window->runsPanel()->runs().size(), std::size_t{2});
    QCOMPARE(window->runsPanel()->runs()[1]->seed, std::uint64_t{5});
    // Another project folder: empty, and remembered.
    test::TempDir other;
    window->openProject(QString::fromStdString(other.path().string()));
    QVERIFY(window->runsPanel()->runs().empty());
    QCOMPARE(QSettings().value("runs/project").toString(),
             QString::fromStdString(other.path().string()));
    window->openProject(QString::fromStdString(project_.path().string()));
    QCOMPARE(window->runsPanel()->runs().size(), std::size_t{2});
  }
};

QTEST_MAIN(TestRunsPanel)
#include "test_runs_panel.moc"
