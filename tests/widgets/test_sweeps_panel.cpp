// The workbench's Sweeps panel on a sweep folder written by the test (plan.json and
// report.json files as `pfslam sweep` writes them): the summary table sorts numerically
// and filters, the figures show, a row becomes a loadable preset, a row's run is offered
// for replay, and a folder that is not a sweep is refused with a message naming the file.
// The workbench opens a sweep from File ▸ Open sweep… (Ctrl+Shift+W, no other action has
// that key) and shows or hides the dock from View ▸ Sweeps.
#include <QApplication>
#include <QComboBox>
#include <QDockWidget>
#include <QFileDialog>
#include <QHeaderView>
#include <QLabel>
#include <QLineEdit>
#include <QMenu>
#include <QMenuBar>
#include <QMessageBox>
#include <QSettings>
#include <QSignalSpy>
#include <QSortFilterProxyModel>
#include <QTableView>
#include <QtTest>

#include <fstream>

#include "common/error.h"
#include "panels/sweeps_panel.h"
#include "slam/slam_options.h"
#include "support/temp_dir.h"
#include "support/workbench_window.h"
#include "workbench/main_window.h"
#include "workbench/workbench_actions.h"

using namespace pfslam;

namespace {

// Three particle counts × two seeds; ATE = 0.3 / particles + 0.001 · seed (m).
void writeSweep(const std::filesystem::path& dir) {
  const std::string preset =
      std::string(std::getenv("PFSLAM_SOURCE_DIR")) + "/resources/presets/demo.json";
  nlohmann::json plan = {{"variedKeys", {"filter.particles"}}, {"runs", nlohmann::json::array()}};
  int n = 0;
  for (int particles : {5, 20, 10}) {
    for (int seed : {1, 2}) {
      const std::string id = "run" + std::to_string(n++);
      plan["runs"].push_back({{"id", id},
                              {"dataset", "demo:1"},
                              {"source", "demo:1"},
                              {"preset", preset},
                              {"engine", "pf"},
                              {"options", {{"filter.particles", particles}}},
                              {"varied", {{"filter.particles", particles}}},
                              {"seed", seed}});
      std::filesystem::create_directories(dir / "runs" / id);
      nlohmann::json parameters = toJson(SlamOptions{});
      parameters["filter"]["particles"] = particles;
      parameters["seed"] = seed;
      const nlohmann::json report = {
          {"wallSeconds", 0.01 * particles},
          {"parameters", parameters},
          {"engines",
           {{{"engine", "pf"},
             {"neff", {{"mean", particles / 2.0}}},
             {"scores",
              {{"groundTruth", {{"ate", {{"rmse", 0.3 / particles + 0.001 * seed}}}}}}}}}}};
      std::ofstream(dir / "runs" / id / "report.json") << report.dump();
    }
  }
  std::ofstream(dir / "plan.json") << plan.dump();
}

int column(QTableView* t, const QString& header) {
  for (int c = 0; c < t->model()->columnCount(); ++c) {
    if (t->model()->headerData(c, Qt::Horizontal).toString() == header) return c;
  }
  return -1;
}

QMenu* menuNamed(QMainWindow& window, const QString& title) {
  for (QAction* a : window.menuBar()->actions()) {
    if (a->menu() && a->text() == title) return a->menu();
  }
  return nullptr;
}

// Answers the next folder dialog with `dir` once it is shown; `seen` tells it was.
void answerFolderDialog(const QString& dir, bool* seen) {
  QTimer::singleShot(200, [dir, seen] {
    auto* dialog = qobject_cast<QFileDialog*>(QApplication::activeModalWidget());
    if (!dialog) return;
    *seen = true;
    dialog->setDirectory(dir);
    static_cast<QDialog*>(dialog)->accept();  // QFileDialog::accept (protected there)
  });
}

}  // namespace

class TestSweepsPanel : public QObject {
  Q_OBJECT
 private slots:
  void showsSortsFiltersAndHandsOn() {
    test::TempDir dir;
    writeSweep(dir.path());
    SweepsPanel panel;
    panel.resize(900, 700);
    panel.show();
    panel.openSweep(QString::fromStdString(dir.path().string()));
    QTableView* t = panel.table();
    QCOMPARE(t->model()->rowCount(), 3);
    const int ate = column(t, "ATE (m)"), particles = column(t, "filter.particles");
    QVERIFY(ate >= 0 && particles >= 0);
    QVERIFY(t->isColumnHidden(column(t, "relations (m)")));  // no run has relations
    t->sortByColumn(ate, Qt::AscendingOrder);
    // Mean ATE over the seeds: 0.3/20 + 0.0015 < 0.3/10 + 0.0015 < 0.3/5 + 0.0015.
    QCOMPARE(t->model()->index(0, particles).data().toDouble(), 20.0);
    QCOMPARE(t->model()->index(2, particles).data().toDouble(), 5.0);
    QVERIFY(qAbs(t->model()->index(0, ate).data().toDouble() - (0.015 + 0.0015)) < 1e-12);
    t->sortByColumn(particles, Qt::AscendingOrder);  // numeric: 5 < 10 < 20
    QCOMPARE(t->model()->index(1, particles).data().toDouble(), 10.0);

    QTest::keyClicks(panel.filterField(), "20");
    QCOMPARE(t->model()->rowCount(), 1);
    panel.filterField()->clear();
    QCOMPARE(t->model()->rowCount(), 3);

    QVERIFY(panel.figureChooser()->count() >= 2);  // ATE vs particles, Pareto
    QVERIFY(!panel.figureView()->pixmap().isNull());

    QSignalSpy params(&panel, &SweepsPanel::parametersRequested);
    QSignalSpy replay(&panel, &SweepsPanel::replayRequested);
    QVERIFY(!panel.useSelectedAsParameters());  // nothing selected yet
    t->selectRow(0);                            // particles 5 (sorted by particles)
    QVERIFY(panel.useSelectedAsParameters());
    QCOMPARE(params.count(), 1);
    const SlamOptions chosen = loadSlamOptions(params.at(0).at(0).toString().toStdString());
    QCOMPARE(chosen.filter.particles, std::size_t(5));
    QVERIFY(panel.replaySelected());
    QCOMPARE(replay.count(), 1);
    QCOMPARE(replay.at(0).at(0).toString(), QString("demo:1"));
    QCOMPARE(replay.at(0).at(2).toString(), QString("pf"));
    const SlamOptions run = loadSlamOptions(replay.at(0).at(1).toString().toStdString());
    QCOMPARE(run.filter.particles, std::size_t(5));
    QCOMPARE(run.seed, std::uint64_t(1));
  }

  void theWorkbenchOpensASweepFromItsMenus() {
    test::TempDir settings, dir;
    QSettings::setDefaultFormat(QSettings::IniFormat);
    QSettings::setPath(QSettings::IniFormat, QSettings::UserScope,
                       QString::fromStdString(settings.path().string()));
    writeSweep(dir.path());
    const QString folder = QString::fromStdString(dir.path().string());
    StartupOptions none;
    none.path.clear();
    MainWindow window(none);
    window.show();
    QVERIFY(QTest::qWaitForWindowExposed(&window));
    QVERIFY(test::activateWindow(window));
    auto* dock = window.findChild<QDockWidget*>("sweepsDock");
    QVERIFY(dock);
    dock->hide();

    QAction* open = window.actions().openSweep;
    QVERIFY(menuNamed(window, "&File")->actions().contains(open));
    QVERIFY(menuNamed(window, "&View")->actions().contains(dock->toggleViewAction()));
    QCOMPARE(dock->toggleViewAction()->text(), QString("Sweeps"));
    QCOMPARE(open->shortcut(), QKeySequence("Ctrl+Shift+W"));
    QMap<QString, QString> keys;  // no two actions of the window share a shortcut
    for (QAction* a : window.findChildren<QAction*>()) {
      for (const QKeySequence& k : a->shortcuts()) {
        const QString text = k.toString();
        QVERIFY2(!keys.contains(text), qPrintable(text + ": " + keys[text] + " and " + a->text()));
        keys[text] = a->text();
      }
    }

    bool asked = false;
    answerFolderDialog(folder, &asked);
    QTest::keyClick(&window, Qt::Key_W, Qt::ControlModifier | Qt::ShiftModifier);
    QVERIFY(asked);
    QTRY_VERIFY(dock->isVisible());
    QCOMPARE(window.sweepsPanel()->sweepDir(), folder);
    QCOMPARE(window.sweepsPanel()->table()->model()->rowCount(), 3);
    const QString shot = qEnvironmentVariable("PFSLAM_SWEEPS_SCREENSHOT");
    if (!shot.isEmpty()) {
      menuNamed(window, "&File")->popup(window.mapToGlobal(QPoint(0, window.menuBar()->height())));
      QTest::qWait(300);
      window.screen()->grabWindow(0).save(shot);
      menuNamed(window, "&File")->hide();
    }

    dock->toggleViewAction()->trigger();  // View ▸ Sweeps hides the dock and shows it again
    QVERIFY(!dock->isVisible());
    dock->toggleViewAction()->trigger();
    QVERIFY(dock->isVisible());

    test::TempDir notASweep;  // refused with a message; the dock keeps its sweep
    window.openSweep(QString::fromStdString(notASweep.path().string()));
    auto* box = window.findChild<QMessageBox*>("errorBox");
    QTRY_VERIFY(box && box->isVisible());
    QVERIFY2(box->text().contains("plan.json"), qPrintable(box->text()));
    box->close();
    QCOMPARE(window.sweepsPanel()->sweepDir(), folder);
  }

  void refusesAFolderThatIsNotASweep() {
    test::TempDir dir;
    SweepsPanel panel;
    try {
      panel.openSweep(QString::fromStdString(dir.path().string()));
      QFAIL("expected a ConfigError");
    } catch (const ConfigError& e) {
      QVERIFY(std::string(e.what()).find("plan.json") != std::string::npos);
    }
    QCOMPARE(panel.table()->model()->rowCount(), 0);
  }
};

QTEST_MAIN(TestSweepsPanel)
#include "test_sweeps_panel.moc"
