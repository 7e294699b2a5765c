#include "eval/map_agreement.h"

#include <cmath>

namespace pfslam {

MapAgreement compareMaps(const GridImage& est, const GroundTruth& truth,
                         const Pose2& estimateToTruth) {
  MapAgreement out;
  if (truth.occupancy.empty() || est.width == 0) return out;
  const Pose2 truthToEstimate = estimateToTruth.inverse();
  const float occupied =
      static_cast<float>(std::log(est.occupiedThreshold / (1.0 - est.occupiedThreshold)));
  const float freeL = static_cast<float>(std::log(est.freeThreshold / (1.0 - est.freeThreshold)));
  std::size_t correct = 0, estOccupied = 0, truePositive = 0, trueOccupiedInside = 0;
  for (int r = 0; r < truth.occupancy.rows; ++r) {
    for (int c = 0; c < truth.occupancy.cols; ++c) {
      const Eigen::Vector2d world(truth.originX + (c + 0.5) * truth.resolution,
                                  truth.originY + (r + 0.5) * truth.resolution);
      const Eigen::Vector2d p = truthToEstimate.transformPoint(world);
      const int ec = static_cast<int>(std::floor((p.x() - est.originX) / est.resolution));
      const int er = static_cast<int>(std::floor((p.y() - est.originY) / est.resolution));
      if (ec < 0 || er < 0 || ec >= est.width || er >= est.height) continue;
      const bool isOccupied = truth.occupancy.at<std::uint8_t>(r, c) > 127;
      const float l = est.at(ec, er);
      trueOccupiedInside += isOccupied ? 1 : 0;
      if (l > occupied) {
        ++out.knownCells;
        ++estOccupied;
        correct += isOccupied ? 1 : 0;
        truePositive += isOccupied ? 1 : 0;
      } else if (l < freeL) {
        ++out.knownCells;
        correct += isOccupied ? 0 : 1;
      }
    }
  }
  const auto ratio = [](std::size_t a, std::size_t b) {
    return b ? static_cast<double>(a) / static_cast<double>(b) : 0.0;
  };
  out.accuracy = ratio(correct, out.knownCells);
  out.occupiedPrecision = ratio(truePositive, estOccupied);
  out.occupiedRecall = ratio(truePositive, trueOccupiedInside);
  return out;
}

}  // namespace pfslam
