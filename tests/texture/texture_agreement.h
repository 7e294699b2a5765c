#pragma once
// Test support: the true body pose at a time, and the agreement of a texture map with
// the simulator's true floor colour map (GroundTruth::floorColour).
#include <algorithm>
#include <cmath>
#include <vector>

#include "data/dataset.h"
#include "geometry/pose2.h"
#include "data/map_images.h"

namespace pfslam::test {

// The true body pose at time t, linearly interpolated between the ground-truth samples.
inline Pose2 truePose(const std::vector<TimedPose>& poses, double t) {
  const auto it = std::lower_bound(poses.begin(), poses.end(), t,
                                   [](const TimedPose& p, double x) { return p.t < x; });
  if (it == poses.begin()) return poses.front().pose;
  if (it == poses.end()) return poses.back().pose;
  const TimedPose& a = *(it - 1);
  const TimedPose& b = *it;
  return interpolate(a.pose, b.pose, (t - a.t) / (b.t - a.t));
}

struct Agreement {
  double meanError = 0.0;  // mean absolute colour difference per channel (0…255)
  double within20 = 0.0;   // fraction of cells whose mean channel error is below 20
  double coverage = 0.0;   // observed free floor cells / free floor cells of the world
  int cells = 0;           // observed cells compared
};

// Compares every observed texture cell with the true floor cell at its centre; cells
// that are solid in the truth (walls, furniture) are skipped (they have no floor colour).
inline Agreement compareWithTruth(const TextureImage& tex, const GroundTruth& gt) {
  Agreement a;
  double sum = 0.0;
  int good = 0;
  for (int r = 0; r < tex.colour.rows; ++r) {
    for (int c = 0; c < tex.colour.cols; ++c) {
      if (!tex.observed.at<std::uint8_t>(r, c)) continue;
      const double x = tex.originX + (c + 0.5) * tex.resolution;
      const double y = tex.originY + (r + 0.5) * tex.resolution;
      const int gc = static_cast<int>(std::floor((x - gt.originX) / gt.resolution));
      const int gr = static_cast<int>(std::floor((y - gt.originY) / gt.resolution));
      if (gc < 0 || gr < 0 || gc >= gt.floorColour.cols || gr >= gt.floorColour.rows) continue;
      if (gt.occupancy.at<std::uint8_t>(gr, gc)) continue;
      const cv::Vec3b t = gt.floorColour.at<cv::Vec3b>(gr, gc), m = tex.colour.at<cv::Vec3b>(r, c);
      const double e =
          (std::abs(t[0] - m[0]) + std::abs(t[1] - m[1]) + std::abs(t[2] - m[2])) / 3.0;
      sum += e;
      good += e < 20.0 ? 1 : 0;
      ++a.cells;
    }
  }
  const int freeCells = cv::countNonZero(gt.occupancy == 0);
  a.meanError = a.cells ? sum / a.cells : 255.0;
  a.within20 = a.cells ? static_cast<double>(good) / a.cells : 0.0;
  a.coverage = static_cast<double>(a.cells) / freeCells;
  return a;
}

}  // namespace pfslam::test
