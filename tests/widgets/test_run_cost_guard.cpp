// RunCost (widgets/workbench/run_cost_guard.h): the workbench's estimate of a run before
// it starts — memory from slam's MemoryEstimate, time scaled from the run in progress —
// and the question it asks before a heavy one (issue 15/16: 99,999 particles ran with a
// 54-minute ETA and no warning).
#include <QAbstractButton>
#include <QApplication>
#include <QMessageBox>
#include <QTimer>
#include <QtTest>

#include "workbench/run_cost_guard.h"

using namespace pfslam;

namespace {

Dataset syntheticDataset() {
  Dataset d;
  for (int i = 0; i < 50; ++i) {
    Scan s;
    s.t = 0.1 * i;
    s.rangeMax = 30.0F;
    s.ranges.assign(181, 5.0F);
    d.scans.push_back(s);
  }
  return d;
}

// A run in progress: half its 1000 events done, 30 s left (60 s for the whole run).
RunFramePtr halfwayFrame() {
  auto f = std::make_shared<RunFrame>();
  f->done = 500;
  f->total = 1000;
  return f;
}

// Answers the next modal message box with `button` once it is shown.
void answerNextQuestion(QMessageBox::StandardButton button, QString* text) {
  QTimer::singleShot(50, [button, text] {
    auto* box = qobject_cast<QMessageBox*>(QApplication::activeModalWidget());
    QVERIFY(box);
    *text = box->text();
    box->button(button)->click();
  });
}

}  // namespace

class TestRunCostGuard : public QObject {
  Q_OBJECT

 private slots:
  void etaScalesWithParticlesFromTheMeasuredRun() {
    const Dataset d = syntheticDataset();
    RunSettings running;
    running.slam.filter.particles = 100;
    RunSettings same = running;
    const RunCost now = runCostOf(same, d, running, halfwayFrame(), 30.0);
    QVERIFY(std::abs(now.etaSeconds - 60.0) < 1.0);
    QVERIFY(!now.isHeavy());
    RunSettings many = running;
    many.slam.filter.particles = 99999;  // ~1000× the work: ~16 h
    const RunCost heavy = runCostOf(many, d, running, halfwayFrame(), 30.0);
    QVERIFY(heavy.etaSeconds > 50.0 * RunCost::kLongRunSeconds);  // 60 s × ~1000
    QVERIFY(heavy.longRun() && heavy.isHeavy());
    // Already long and not made slower: not asked about again.
    const RunCost again = runCostOf(many, d, many, halfwayFrame(), 30000.0);
    QVERIFY(again.etaSeconds > RunCost::kLongRunSeconds && !again.longRun());
    QVERIFY(costText(heavy).contains("run \u2248"));
    QVERIFY(costText(heavy).contains(" h"));
    // Not running: no time estimate, memory only.
    const RunCost idle = runCostOf(many, d, running, nullptr, -1.0);
    QCOMPARE(idle.etaSeconds, -1.0);
    QVERIFY(!costText(idle).contains("run"));
    QVERIFY(costText(idle).startsWith("Memory \u2248"));
  }

  void memoryBeyondTheLimitIsHeavyAndNamesTheOption() {
    const Dataset d = syntheticDataset();
    RunSettings fine;
    fine.slam.mapping.resolution = 0.001;
    fine.slam.mapping.initialSize = 100.0;  // 1e10 cells per grid, 150 GB
    const RunCost cost = runCostOf(fine, d, fine, nullptr, -1.0);
    QVERIFY(cost.memoryBytes > 50e9);
    QCOMPARE(cost.drivingOption, QString("mapping.resolution"));
    QCOMPARE(cost.overMemory(), cost.memoryBytes > cost.memoryLimit);
    RunCost forced = cost;
    forced.memoryLimit = 1e9;
    QVERIFY(forced.overMemory() && forced.isHeavy());
  }

  void questionNamesTheCostAndReturnsTheAnswer() {
    RunCost cost;
    cost.memoryBytes = 96e9;
    cost.memoryLimit = 12e9;
    cost.drivingOption = "mapping.resolution";
    cost.etaSeconds = 3240.0;
    cost.slowdown = 1000.0;
    QString text;
    answerNextQuestion(QMessageBox::No, &text);
    QVERIFY(!confirmRunCost(nullptr, cost));
    QVERIFY(text.contains("96.0 GB") && text.contains("12.0 GB"));
    QVERIFY(text.contains("mapping.resolution"));
    QVERIFY(text.contains("54 min"));
    answerNextQuestion(QMessageBox::Yes, &text);
    QVERIFY(confirmRunCost(nullptr, cost));
  }
};

QTEST_MAIN(TestRunCostGuard)
#include "test_run_cost_guard.moc"
