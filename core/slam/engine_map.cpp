#include "slam/engine_map.h"

#include <cmath>

#include "geometry/angle.h"

namespace pfslam {

EngineMap::EngineMap(const SlamOptions& options, GridRasters rasters)
    : options_(options),
      rasters_(rasters),
      grid_(options.mapping, {0.0, 0.0}, rasters),
      gate_({.distance = options.mapping.updateDistance, .angle = options.mapping.updateAngle}) {}

void EngineMap::reset() {
  grid_ = OccupancyGrid(options_.mapping, {0.0, 0.0}, rasters_);
  scan_.clear();
  trajectory_.clear();
  scans_ = 0;
  lastIntegrated_.reset();
  gate_.reset();
  image_.reset();
  imageRevision_ = ~std::uint64_t{0};
}

const PreparedScan& EngineMap::prepare(const Dataset& dataset, std::size_t index) {
  prepareScan(dataset.scans.at(index), dataset.robot, options_.scan, scan_);
  return scan_;
}

void EngineMap::addPose(double t, const Pose2& bodyPose) {
  trajectory_.push_back({t, bodyPose});
}

bool EngineMap::integrate(double t, const Pose2& bodyPose) {
  return integrate(t, bodyPose, bodyPose);
}

bool EngineMap::integrate(double t, const Pose2& bodyPose, const Pose2& reportedPose) {
  trajectory_.push_back({t, reportedPose});
  ++scans_;
  if (lastIntegrated_) {
    const Pose2& last = *lastIntegrated_;
    gate_.setDisplacement(std::hypot(bodyPose.x - last.x, bodyPose.y - last.y),
                          wrapAngle(bodyPose.theta - last.theta));
  }
  if (!gate_.due(t)) return false;
  grid_.integrate(scan_, bodyPose);
  lastIntegrated_ = bodyPose;
  gate_.restart(t);
  return true;
}

void EngineMap::fillSnapshot(Snapshot& s, const Pose2& bodyPose) const {
  std::shared_ptr<const GridImage> image = image_.lock();
  if (!image || imageRevision_ != grid_.revision()) {
    image = std::make_shared<const GridImage>(grid_.toImage());
    image_ = image;
    imageRevision_ = grid_.revision();
  }
  s.grid = std::move(image);
  s.trajectory = trajectory_;
  s.scansProcessed = scans_;
  const double c = std::cos(bodyPose.theta), sn = std::sin(bodyPose.theta);
  s.scanWorld.clear();
  s.scanWorld.reserve(scan_.hits.size());
  for (const auto& p : scan_.hits) {
    s.scanWorld.emplace_back(static_cast<float>(bodyPose.x + c * p.x() - sn * p.y()),
                             static_cast<float>(bodyPose.y + sn * p.x() + c * p.y()));
  }
}

}  // namespace pfslam
