// The three main run figures (map, comparison, N_eff) against tests/baselines/*.png.
//
// Metric: mean absolute difference over all pixels and channels (0–255 scale).
// Threshold kMaxMeanAbsDiff = 2.0: anti-aliasing and font hinting differences between
// Mesa versions stay well below 1; a moved line, a changed colour or a missing legend
// gives 3 or more. On failure the actual image and an amplified diff (×4) are written
// to $PFSLAM_BINARY_DIR/test-output/scene/. PFSLAM_UPDATE_BASELINES=1 rewrites the
// baselines in the source tree instead of comparing.
#include <QtTest>

#include <cstdlib>

#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include "scene/figure_export.h"
#include "scene/run_figures.h"
#include "scene_fixtures.h"

using namespace pfslam;
using namespace pfslam::test;

namespace {

constexpr double kMaxMeanAbsDiff = 2.0;

FigureOptions smallFigures() {
  FigureOptions o;
  o.width = 800;
  o.height = 600;
  o.dpi = 100.0;  // 10 pt = 14 px
  return o;
}

RunFigureInputs inputs(const RoomRun& run) {
  return {run.primary, run.compared, run.groundTruth, &run.primaryHistory, &run.comparedHistory};
}

std::filesystem::path env(const char* name) {
  const char* v = std::getenv(name);
  return v ? std::filesystem::path(v) : std::filesystem::path();
}

void compareWithBaseline(const cv::Mat& rgb, const std::string& name) {
  const auto baseline = env("PFSLAM_SOURCE_DIR") / "tests" / "baselines" / (name + ".png");
  if (std::getenv("PFSLAM_UPDATE_BASELINES") &&
      std::string(std::getenv("PFSLAM_UPDATE_BASELINES")) == "1") {
    writePng(rgb, baseline, 100.0);
    qInfo("baseline updated: %s", baseline.c_str());
    return;
  }
  cv::Mat expected = cv::imread(baseline.string(), cv::IMREAD_COLOR);
  QVERIFY2(!expected.empty(), ("missing baseline " + baseline.string()).c_str());
  cv::cvtColor(expected, expected, cv::COLOR_BGR2RGB);
  QCOMPARE(rgb.size(), expected.size());
  cv::Mat diff;
  cv::absdiff(rgb, expected, diff);
  const cv::Scalar perChannel = cv::mean(diff);
  const double mad = (perChannel[0] + perChannel[1] + perChannel[2]) / 3.0;
  if (mad > kMaxMeanAbsDiff) {
    const auto out = env("PFSLAM_BINARY_DIR") / "test-output" / "scene";
    std::filesystem::create_directories(out);
    writePng(rgb, out / (name + "_actual.png"));
    const cv::Mat amplified = diff * 4;  // saturates at 255
    writePng(amplified, out / (name + "_diff.png"));
    qWarning("%s: actual and diff written to %s", name.c_str(), out.c_str());
  }
  QVERIFY2(mad <= kMaxMeanAbsDiff, (name + ": mean absolute difference " + std::to_string(mad) +
                                    " > " + std::to_string(kMaxMeanAbsDiff))
                                       .c_str());
}

}  // namespace

class TestFigureBaselines : public QObject {
  Q_OBJECT

 private slots:
  void mapFigure() {
    const RoomRun run = makeRoomRun();
    compareWithBaseline(renderMapFigure(inputs(run), smallFigures()), "map");
  }

  void comparisonFigure() {
    const RoomRun run = makeRoomRun();
    const cv::Mat image = renderComparisonFigure(inputs(run), smallFigures());
    QCOMPARE(image.cols, 1600);
    compareWithBaseline(image, "comparison");
  }

  void neffFigure() {
    const RoomRun run = makeRoomRun();
    compareWithBaseline(renderNeffFigure(run.primaryHistory, smallFigures()), "neff");
  }
};

QTEST_GUILESS_MAIN(TestFigureBaselines)
#include "test_figure_baselines.moc"
