// The correlation matcher on the tiled OccupancyGrid: windows that straddle tile borders
// (read from the halo of the endpoint's tile) score exactly what a dense reference map —
// built from the grid's log-odds alone — gives, for the vector kernels and the scalar
// path, binary and smoothed scores, and for endpoints beyond every tile.
#include <QtTest>

#include <cmath>
#include <random>
#include <vector>

#include "observation/correlation_matcher.h"

using namespace pfslam;

namespace {

// A dense copy of the grid's binary and smoothed values over its cells and `pad` cells
// around them, from logOdds() only.
struct DenseReference {
  int pad = 0, width = 0, height = 0;
  std::vector<int> binary, smoothed;
  DenseReference(const OccupancyGrid& g, const MappingOptions& o, int padCells) : pad(padCells) {
    width = g.width() + 2 * pad;
    height = g.height() + 2 * pad;
    const float occupied =
        static_cast<float>(std::log(o.occupiedThreshold / (1.0 - o.occupiedThreshold)));
    binary.assign(static_cast<std::size_t>(width) * height, 0);
    smoothed = binary;
    for (int row = 0; row < g.height(); ++row) {
      for (int col = 0; col < g.width(); ++col)
        binary[index(col, row)] = g.logOdds(col, row) > occupied ? 1 : 0;
    }
    for (int row = 1 - pad; row < g.height() + pad - 1; ++row) {
      for (int col = 1 - pad; col < g.width() + pad - 1; ++col) {
        int v = binary[index(col, row)] ? 2 : 0;
        for (int dr = -1; dr <= 1 && v == 0; ++dr) {
          for (int dc = -1; dc <= 1; ++dc) v = binary[index(col + dc, row + dr)] ? 1 : v;
        }
        smoothed[index(col, row)] = v;
      }
    }
  }
  std::size_t index(int col, int row) const {
    return static_cast<std::size_t>(row + pad) * width + (col + pad);
  }
  int at(int col, int row, bool smooth) const {
    if (col < -pad || row < -pad || col >= width - pad || row >= height - pad) return 0;
    return (smooth ? smoothed : binary)[index(col, row)];
  }
};

}  // namespace

class TestCorrelationTiles : public QObject {
  Q_OBJECT
 private slots:
  void windowsAcrossTileBordersScoreAsADenseMap() {
    // A 6 m grid at 5 cm centred on a tile corner of the lattice (world (0, 0)), mapped
    // from random poses around it by random scans: walls on every side of the borders.
    MappingOptions o;
    o.initialSize = 6.0;
    OccupancyGrid g(o);
    std::mt19937 rng(11);
    std::uniform_real_distribution<double> u(-1.0, 1.0);
    for (int scanIndex = 0; scanIndex < 80; ++scanIndex) {
      PreparedScan scan;
      for (int i = 0; i < 90; ++i) {
        const double r = 0.4 + 2.5 * (0.5 + 0.5 * u(rng)), a = M_PI * u(rng);
        scan.hits.emplace_back(static_cast<float>(r * std::cos(a)),
                               static_cast<float>(r * std::sin(a)));
      }
      g.integrate(scan, Pose2{1.2 * u(rng), 1.2 * u(rng), M_PI * u(rng)});
    }
    QVERIFY(g.tileCount() >= 4);  // the map spans the four tiles around the corner
    const int pad = 2 * CorrelationOptions::kMaxWindowHalfCells + 20;
    const DenseReference dense(g, o, pad);
    // Random 200-endpoint scans (within 5 m: some beyond the grid, where no tile is)
    // from random poses near the corner.
    const double inv = 1.0 / g.resolution();
    int compared = 0, nonZero = 0;
    for (int trial = 0; trial < 24; ++trial) {
      std::vector<Eigen::Vector2f> body;
      for (int i = 0; i < 200; ++i) {
        const double r = 0.2 + 4.8 * (0.5 + 0.5 * u(rng)), a = M_PI * u(rng);
        body.emplace_back(static_cast<float>(r * std::cos(a)), static_cast<float>(r * std::sin(a)));
      }
      const Pose2 pose{0.8 * u(rng), 0.8 * u(rng), M_PI * u(rng)};
      for (int k : {0, 4, 7, 10, CorrelationOptions::kMaxWindowHalfCells}) {
        for (CorrelationScore score :
             {CorrelationScore::Binary, CorrelationScore::SmoothedBinary}) {
          CorrelationOptions co;
          co.windowHalfCells = k;
          co.score = score;
          const CorrelationMatcher m(co);
          CorrelationWorkspace work;
          std::vector<double> window;
          m.scoreWindow(g, body, pose, work, window);
          const int side = 2 * k + 1;
          const bool smooth = score == CorrelationScore::SmoothedBinary;
          const double c = std::cos(pose.theta) * inv, s = std::sin(pose.theta) * inv;
          // The endpoint's cell as the matcher rounds it (floor through a 2^24 bias).
          const double bias = 1 << 24;
          const double px = (pose.x - g.originX()) * inv + bias;
          const double py = (pose.y - g.originY()) * inv + bias;
          for (int dy = -k; dy <= k; ++dy) {
            for (int dx = -k; dx <= k; ++dx) {
              long expected = 0;
              for (const auto& b : body) {
                const int col = static_cast<int>(std::floor(px + c * b.x() - s * b.y()) - bias);
                const int row = static_cast<int>(std::floor(py + s * b.x() + c * b.y()) - bias);
                expected += dense.at(col + dx, row + dy, smooth);
              }
              const double got = window[static_cast<std::size_t>((dy + k) * side + dx + k)];
              if (got != double(expected)) {
                QFAIL(qPrintable(QString("k %1 %2 shift (%3, %4): %5 vs dense %6")
                                     .arg(k)
                                     .arg(smooth ? "smoothed" : "binary")
                                     .arg(dx)
                                     .arg(dy)
                                     .arg(got)
                                     .arg(expected)));
              }
              ++compared;
              nonZero += expected > 0 ? 1 : 0;
            }
          }
        }
      }
    }
    QVERIFY2(nonZero > compared / 2, qPrintable(QString("%1 of %2").arg(nonZero).arg(compared)));
  }
};

QTEST_GUILESS_MAIN(TestCorrelationTiles)
#include "test_correlation_tiles.moc"
