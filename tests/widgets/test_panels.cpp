// Panels driven as a user would: typed values reach the options, display-only fields do
// not ask for a restart, presets round-trip through slam's JSON functions, the playback
// timeline follows the run until the user moves it.
#include <QtTest>

#include <cmath>

#include <QComboBox>
#include <QDoubleSpinBox>
#include <QLabel>
#include <QSignalSpy>
#include <QSlider>
#include <QSpinBox>
#include <QWheelEvent>

#include <filesystem>
#include <fstream>

#include "common/error.h"
#include "panels/dataset_panel.h"
#include "panels/parameters_panel.h"
#include "panels/playback_panel.h"
#include "support/temp_dir.h"
#include "workbench/metatypes.h"

using namespace pfslam;

namespace {

void typeInto(QAbstractSpinBox* box, const QString& text) {
  box->setFocus();
  box->selectAll();
  QTest::keyClicks(box, text);
  QTest::keyClick(box, Qt::Key_Enter);
}

}  // namespace

class TestPanels : public QObject {
  Q_OBJECT
 private slots:
  void particleCountTypedRestarts() {
    ParametersPanel panel;
    panel.show();
    QSignalSpy spy(&panel, &ParametersPanel::optionsChanged);
    auto* particles = qobject_cast<QSpinBox*>(panel.field("filter.particles"));
    QVERIFY(particles);
    QCOMPARE(particles->suffix(), QString(" particles"));
    QVERIFY(!particles->toolTip().isEmpty());
    typeInto(particles, "37");
    QCOMPARE(panel.options().filter.particles, std::size_t{37});
    QVERIFY(!spy.isEmpty());
    QCOMPARE(spy.last().at(1).toBool(), true);
  }

  void rangesClampInput() {
    ParametersPanel panel;
    auto* ratio = qobject_cast<QDoubleSpinBox*>(panel.field("filter.resampleRatio"));
    QVERIFY(ratio);
    ratio->setValue(7.0);  // above the valid range [0, 1]
    QCOMPARE(panel.options().filter.resampleRatio, 1.0);
  }

  void thresholdsAreDisplayOnly() {
    ParametersPanel panel;
    QSignalSpy spy(&panel, &ParametersPanel::optionsChanged);
    auto* occupied = qobject_cast<QDoubleSpinBox*>(panel.field("mapping.occupiedThreshold"));
    QVERIFY(occupied);
    occupied->setValue(0.8);
    QCOMPARE(spy.size(), 1);
    QCOMPARE(spy.last().at(1).toBool(), false);
    QCOMPARE(panel.options().mapping.occupiedThreshold, 0.8);
  }

  void degreesShownRadiansStored() {
    ParametersPanel panel;
    auto* yaw = qobject_cast<QDoubleSpinBox*>(panel.field("correlation.yawStep"));
    QVERIFY(yaw);
    QCOMPARE(yaw->suffix(), QString(" °"));
    yaw->setValue(1.0);
    QVERIFY(std::abs(panel.options().correlation.yawStep - 3.14159265358979 / 180.0) < 1e-9);
  }

  void presetRoundTrip() {
    test::TempDir dir;
    ParametersPanel panel;
    qobject_cast<QSpinBox*>(panel.field("filter.particles"))->setValue(123);
    qobject_cast<QComboBox*>(panel.field("filter.resampler"))->setCurrentIndex(2);
    const QString file = QString::fromStdString((dir / "mine.json").string());
    panel.savePreset(file);
    ParametersPanel other;
    QSignalSpy applied(&other, &ParametersPanel::presetApplied);
    other.loadPreset(file);
    QCOMPARE(applied.size(), 1);
    QCOMPARE(other.options().filter.particles, std::size_t{123});
    QCOMPARE(other.options().filter.resampler, ResampleMethod::Multinomial);
    QCOMPARE(qobject_cast<QSpinBox*>(other.field("filter.particles"))->value(), 123);
  }

  void unknownPresetKeyIsAnError() {
    test::TempDir dir;
    const auto file = dir / "bad.json";
    std::ofstream(file) << R"({"filter": {"particels": 5}})";
    ParametersPanel panel;
    bool threw = false;
    try {
      panel.loadPreset(QString::fromStdString(file.string()));
    } catch (const ConfigError& e) {
      threw = true;
      QVERIFY(QString(e.what()).contains("particels"));
    }
    QVERIFY(threw);
    QCOMPARE(panel.options().filter.particles, SlamOptions{}.filter.particles);
  }

  void datasetPanelSettings() {
    DatasetPanel panel;
    QSignalSpy spy(&panel, &DatasetPanel::settingsEdited);
    panel.timeBeginField()->setValue(2.5);
    panel.decimationField()->setValue(3);
    panel.maxRangeField()->setValue(12.0);
    QCOMPARE(spy.size(), 3);
    RunSettings settings;
    panel.applyTo(settings);
    QCOMPARE(settings.timeBegin, 2.5);
    QVERIFY(std::isinf(settings.timeEnd));  // "end" until narrowed
    QCOMPARE(settings.slam.scan.beamStride, 3);
    QCOMPARE(settings.slam.scan.maxRange, 12.0);
    panel.timeEndField()->setValue(10.0);
    panel.applyTo(settings);
    QCOMPARE(settings.timeEnd, 10.0);
  }

  void timelineFollowsUntilMoved() {
    QAction run("Run"), step("Step"), restart("Restart");
    PlaybackPanel panel({&run, &step, &restart});
    panel.setRecordedCount(5);
    QCOMPARE(panel.timeline()->value(), 4);
    QVERIFY(panel.followsLive());
    QSignalSpy spy(&panel, &PlaybackPanel::scrubbed);
    panel.timeline()->setValue(1);
    QCOMPARE(spy.size(), 1);
    QCOMPARE(spy.last().at(0).toInt(), 1);
    QCOMPARE(spy.last().at(1).toBool(), false);
    panel.setRecordedCount(8);  // the run goes on: the slider stays where the user put it
    QCOMPARE(panel.timeline()->value(), 1);
    QCOMPARE(panel.speed(), 0.0);
    panel.speedBox()->setCurrentIndex(2);
    QCOMPARE(panel.speed(), 10.0);
  }

  // The CARMEN preset uses the smoothed binary score, sub-cell refinement and degeneracy
  // awareness: the form shows them (a combo without the item would show nothing and
  // write back −1).
  void carmenPresetShowsEveryScoreOption() {
    ParametersPanel panel;
    panel.loadPreset(QString::fromStdString(findPreset("carmen").string()));
    const SlamOptions expected = loadSlamOptions(findPreset("carmen"));
    auto* score = qobject_cast<QComboBox*>(panel.field("correlation.score"));
    QVERIFY(score);
    QCOMPARE(score->count(), 3);
    QCOMPARE(score->currentIndex(), static_cast<int>(expected.correlation.score));
    auto* refine = qobject_cast<QComboBox*>(panel.field("correlation.subCellRefine"));
    QVERIFY(refine);
    QCOMPARE(refine->currentIndex(), expected.correlation.subCellRefine ? 1 : 0);
    auto* update = qobject_cast<QDoubleSpinBox*>(panel.field("mapping.updateDistance"));
    QVERIFY(update);
    QCOMPARE(update->value(), expected.mapping.updateDistance);
    auto* degenerate = qobject_cast<QDoubleSpinBox*>(panel.field("correlation.degeneracyRatio"));
    QVERIFY(degenerate);
    QCOMPARE(degenerate->value(), expected.correlation.degeneracyRatio);
    QVERIFY(degenerate->value() > 0.0);  // the preset turns it on
    degenerate->setValue(0.0);
    QCOMPARE(panel.options().correlation.degeneracyRatio, 0.0);
    auto* skip = qobject_cast<QComboBox*>(panel.field("filter.skipStationary"));
    QVERIFY(skip);
    QCOMPARE(skip->currentIndex(), 1);  // the preset skips scans at a standstill
    QVERIFY(expected.filter.skipStationary);
    skip->setCurrentIndex(0);
    QVERIFY(!panel.options().filter.skipStationary);
    auto* wide = qobject_cast<QComboBox*>(panel.field("correlation.wideMatch"));
    QVERIFY(wide);
    QCOMPARE(wide->currentIndex(), 1);  // and recovers with the wide window
    auto* below = qobject_cast<QDoubleSpinBox*>(panel.field("correlation.wideMatchBelow"));
    QVERIFY(below);
    QCOMPARE(below->value(), expected.correlation.wideMatchBelow);
    auto* yaw = qobject_cast<QDoubleSpinBox*>(panel.field("correlation.wideAngularWindow"));
    QVERIFY(yaw);
    QCOMPARE(panel.options().correlation.wide.angularWindow,
             expected.correlation.wide.angularWindow);
    QVERIFY(std::abs(yaw->value() - 57.2958) < 0.01);  // shown in degrees
    yaw->setValue(30.0);
    QVERIFY(std::abs(panel.options().correlation.wide.angularWindow - 0.5236) < 1e-4);
    for (const char* key : {"correlation.wideMinScore", "correlation.wideLinearWindow"})
      QVERIFY2(panel.field(key), key);
    auto* estimate = qobject_cast<QDoubleSpinBox*>(panel.field("filter.estimateRadius"));
    QVERIFY(estimate);
    QCOMPARE(estimate->value(), expected.filter.estimateRadius);
    estimate->setValue(0.2);
    QCOMPARE(panel.options().filter.estimateRadius, 0.2);
    score->setCurrentIndex(0);
    QCOMPARE(panel.options().correlation.score, CorrelationScore::Binary);
    auto* path = qobject_cast<QComboBox*>(panel.field("rbpf.pathAtMean"));
    QVERIFY(path);
    QCOMPARE(path->currentIndex(), 1);  // the preset reports the proposals' means
    QVERIFY(expected.rbpf.pathAtMean);
    path->setCurrentIndex(0);
    QVERIFY(!panel.options().rbpf.pathAtMean);
    // Both engines close loops at a revisit 20 m of travel on, scored on the old map.
    for (const char* key : {"correlation.wideRevisitDistance", "rbpf.wideRevisitDistance"}) {
      auto* revisit = qobject_cast<QDoubleSpinBox*>(panel.field(key));
      QVERIFY2(revisit, key);
      QCOMPARE(revisit->value(), 20.0);
      QCOMPARE(revisit->suffix(), QString(" m"));
    }
    for (const char* key : {"correlation.wideOldMap", "rbpf.wideOldMap", "rbpf.wideMatch"}) {
      auto* on = qobject_cast<QComboBox*>(panel.field(key));
      QVERIFY2(on && on->currentIndex() == 1, key);
    }
    qobject_cast<QDoubleSpinBox*>(panel.field("correlation.wideRevisitDistance"))->setValue(0.0);
    QCOMPARE(panel.options().correlation.wideRevisitDistance, 0.0);
    QCOMPARE(panel.options().rbpf.wideRevisitDistance, expected.rbpf.wideRevisitDistance);
    // rbpf's wide recovery and its motion-model bound.
    auto* sigmas = qobject_cast<QDoubleSpinBox*>(panel.field("rbpf.wideMaxSigmas"));
    auto* far = qobject_cast<QDoubleSpinBox*>(panel.field("rbpf.wideFarFraction"));
    auto* rbpfBelow = qobject_cast<QDoubleSpinBox*>(panel.field("rbpf.wideMatchBelow"));
    QVERIFY(sigmas && far && rbpfBelow);
    QCOMPARE(sigmas->value(), expected.rbpf.wideMaxSigmas);
    QCOMPARE(far->value(), expected.rbpf.wideFarFraction);
    QCOMPARE(rbpfBelow->value(), expected.rbpf.wideMatchBelow);
    far->setValue(1.0);
    QCOMPARE(panel.options().rbpf.wideFarFraction, 1.0);
    // rbpf's grid keeps the walls that grazing rays cross just before their endpoints.
    auto* guard = qobject_cast<QSpinBox*>(panel.field("rbpf.mapping.hitGuardCells"));
    auto* pfGuard = qobject_cast<QSpinBox*>(panel.field("mapping.hitGuardCells"));
    QVERIFY(guard && pfGuard);
    QCOMPARE(guard->value(), expected.rbpf.mapping.hitGuardCells);
    QVERIFY(guard->value() > 0);
    QCOMPARE(pfGuard->value(), expected.mapping.hitGuardCells);
    guard->setValue(0);
    QCOMPARE(panel.options().rbpf.mapping.hitGuardCells, 0);
    QCOMPARE(panel.options().mapping.hitGuardCells, expected.mapping.hitGuardCells);
  }

  // The rbpf engine's own fields: typed values reach options().rbpf and restart the run.
  void rbpfFieldsEditTheRbpfOptions() {
    ParametersPanel panel;
    panel.show();
    QSignalSpy spy(&panel, &ParametersPanel::optionsChanged);
    auto* particles = qobject_cast<QSpinBox*>(panel.field("rbpf.filter.particles"));
    QVERIFY(particles);
    QVERIFY(!particles->toolTip().isEmpty());
    typeInto(particles, "42");
    QCOMPARE(panel.options().rbpf.filter.particles, std::size_t{42});
    QCOMPARE(panel.options().filter.particles, SlamOptions{}.filter.particles);
    QCOMPARE(spy.last().at(1).toBool(), true);
    auto* turn = qobject_cast<QDoubleSpinBox*>(panel.field("rbpf.mapping.updateAngle"));
    QVERIFY(turn);
    QCOMPARE(turn->suffix(), QString(" °"));
    turn->setValue(90.0);
    QVERIFY(std::abs(panel.options().rbpf.mapping.updateAngle - 3.14159265358979 / 2.0) < 1e-9);
  }

  // Scrolling the form over a field that has no focus leaves its value (and the run) alone.
  void editsAreMarkedResetPerFieldAndKeptAcrossPresets() {
    // Issue 15, defect 7: a new dataset's preset does not silently replace tuned values.
    ParametersPanel panel;
    const SlamOptions demo = loadSlamOptions(findPreset("demo"));
    const SlamOptions carmen = loadSlamOptions(findPreset("carmen"));
    panel.setOptions(demo, "demo.json");
    QVERIFY(panel.editedKeys().isEmpty());
    auto* particles = qobject_cast<QSpinBox*>(panel.field("filter.particles"));
    auto* reset = panel.findChild<QWidget*>("filter.particles/reset");
    QVERIFY(particles && reset);
    QVERIFY(reset->isHidden());
    const int tuned = static_cast<int>(demo.filter.particles) + 7;
    particles->setValue(tuned);
    QCOMPARE(panel.editedKeys(), QStringList{"filter.particles"});
    QVERIFY(!reset->isHidden());  // the changed field is marked with its reset button
    // A new dataset's preset: the edit stays, everything else is the new preset's.
    const QStringList kept = panel.setPresetKeepingEdits(carmen, "carmen.json");
    QCOMPARE(kept, QStringList{"filter.particles"});
    QCOMPARE(panel.options().filter.particles, std::size_t(tuned));
    QCOMPARE(panel.options().mapping.resolution, carmen.mapping.resolution);
    QCOMPARE(panel.presetOptions().filter.particles, carmen.filter.particles);
    // Reset that one field: the preset's value, no edits left, one restart asked for.
    QSignalSpy changed(&panel, &ParametersPanel::optionsChanged);
    QTest::mouseClick(reset, Qt::LeftButton);
    QCOMPARE(changed.count(), 1);
    QCOMPARE(panel.options().filter.particles, carmen.filter.particles);
    QCOMPARE(particles->value(), static_cast<int>(carmen.filter.particles));
    QVERIFY(panel.editedKeys().isEmpty());
    QVERIFY(reset->isHidden());
  }

  void wheelOverUnfocusedFieldDoesNotEdit() {
    ParametersPanel panel;
    panel.show();
    QSignalSpy spy(&panel, &ParametersPanel::optionsChanged);
    auto* temperature = qobject_cast<QDoubleSpinBox*>(panel.field("correlation.temperature"));
    auto* score = qobject_cast<QComboBox*>(panel.field("correlation.score"));
    QVERIFY(temperature && score);
    QVERIFY(!temperature->hasFocus() && !score->hasFocus());
    const double before = temperature->value();
    const int index = score->currentIndex();
    for (QWidget* field : {static_cast<QWidget*>(temperature), static_cast<QWidget*>(score)}) {
      const QPointF at(field->width() / 2.0, field->height() / 2.0);
      QWheelEvent wheel(at, field->mapToGlobal(at), QPoint(), QPoint(0, -120), Qt::NoButton,
                        Qt::NoModifier, Qt::NoScrollPhase, false);
      QCoreApplication::sendEvent(field, &wheel);
    }
    QCOMPARE(temperature->value(), before);
    QCOMPARE(score->currentIndex(), index);
    QCOMPARE(spy.size(), 0);
  }

  // Issue 13: ranges, units and tooltips come from the option schema, and an edit goes
  // through the parser: refused with its message (naming the key), not applied.
  void fieldsReadTheSchemaAndEditsAreValidated() {
    ParametersPanel panel;
    panel.show();
    auto* window = qobject_cast<QSpinBox*>(panel.field("correlation.windowHalfCells"));
    QVERIFY(window);
    QCOMPARE(window->maximum(), 24);  // the parser's bound (the form had its own, 20)
    QVERIFY(window->toolTip().contains("Key: correlation.windowHalfCells"));
    QVERIFY(window->toolTip().contains("Used by: pf"));
    auto* rbpfParticles = qobject_cast<QSpinBox*>(panel.field("rbpf.filter.particles"));
    QCOMPARE(rbpfParticles->maximum(), 10000);
    QVERIFY(rbpfParticles->toolTip().contains("Used by: rbpf"));

    QSignalSpy changed(&panel, &ParametersPanel::optionsChanged);
    QSignalSpy rejected(&panel, &ParametersPanel::editRejected);
    auto* temperature = qobject_cast<QDoubleSpinBox*>(panel.field("correlation.temperature"));
    const double before = panel.options().correlation.temperature;
    typeInto(temperature, "0");  // the schema: > 0
    QCOMPARE(changed.size(), 0);
    QCOMPARE(rejected.size(), 1);
    QCOMPARE(rejected.last().at(0).toString(),
             QString("correlation.temperature: expected a positive number"));
    auto* error = panel.findChild<QLabel*>("parameters.error");
    QVERIFY(error && error->isVisible());
    QCOMPARE(error->text(), rejected.last().at(0).toString());
    QCOMPARE(panel.options().correlation.temperature, before);
    QCOMPARE(temperature->value(), before);  // the form shows the value in force
    // A check across fields: free above occupied is refused too.
    auto* free = qobject_cast<QDoubleSpinBox*>(panel.field("mapping.freeThreshold"));
    typeInto(free, "0.9");
    QCOMPARE(rejected.size(), 2);
    QVERIFY(rejected.last().at(0).toString().startsWith("mapping.occupiedThreshold:"));
    QCOMPARE(panel.options().mapping.freeThreshold, SlamOptions{}.mapping.freeThreshold);
    // A valid edit clears the message and is applied.
    typeInto(temperature, "2.5");
    QCOMPARE(panel.options().correlation.temperature, 2.5);
    QVERIFY(!error->isVisible());
    QCOMPARE(changed.size(), 1);
  }

  // A preset of the previous release loads in the form as its migrated successor does,
  // and says which keys were renamed.
  void olderPresetLoadsWithItsRenamedKeysSaid() {
    const std::filesystem::path source = PFSLAM_SOURCE_DIR_FOR_TESTS;
    ParametersPanel panel;
    QSignalSpy said(&panel, &ParametersPanel::presetError);
    panel.loadPreset(
        QString::fromStdString((source / "tests/data/presets-previous/demo.json").string()));
    QCOMPARE(said.size(), 1);
    const QString message = said.last().at(0).toString();
    QVERIFY(message.contains("rbpf.linearUpdate is now rbpf.mapping.updateDistance"));
    QVERIFY(message.contains("rbpf.stt is now rbpf.motion.alpha1"));
    const SlamOptions migrated = loadSlamOptions(source / "resources/presets/demo.json");
    QCOMPARE(toJson(panel.options()).dump(), toJson(migrated).dump());
    auto* particles = qobject_cast<QSpinBox*>(panel.field("rbpf.filter.particles"));
    QCOMPARE(particles->value(), static_cast<int>(migrated.rbpf.filter.particles));
  }
};

QTEST_MAIN(TestPanels)
#include "test_panels.moc"
