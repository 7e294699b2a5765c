#pragma once
// Snapshot: an immutable copy of an engine's state for views and exports
// (DESIGN.md, Threading: results leave the worker as shared_ptr<const Snapshot>).
#include <cstddef>
#include <limits>
#include <memory>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "data/map_images.h"
#include "geometry/pose2.h"

namespace pfslam {

// Per-step statistics returned by SlamEngine::step().
struct StepStats {
  std::size_t step = 0;  // index of the event in the stream
  double t = 0.0;        // event time, seconds
  bool updated = false;  // a scan update happened in this step
  double neff = 0.0;     // effective sample size 1/Σw² after the update
  bool resampled = false;
  // rbpf's adaptive odometry prior (rbpf_options.h: adaptivePrior) at this update: the
  // scale its match prior was multiplied by, and the running mean of the squared strong-
  // axis offsets after it (odometry σ²). NaN for engines or runs without it.
  double priorScale = std::numeric_limits<double>::quiet_NaN();
  double offsetVariance = std::numeric_limits<double>::quiet_NaN();
  Pose2 bestPose;
  // Wall time per phase, milliseconds.
  double predictMs = 0.0;
  double updateMs = 0.0;
  double mapMs = 0.0;
  double resampleMs = 0.0;
  double textureMs = 0.0;
};

struct Snapshot {
  std::string engine;  // "pf", "dr", ...
  std::size_t step = 0;
  std::size_t scansProcessed = 0;
  double t = 0.0;
  Pose2 bestPose;
  std::shared_ptr<const GridImage> grid;        // may be shared by consecutive snapshots
  std::shared_ptr<const TextureImage> texture;  // null when the dataset has no images
  std::vector<Pose2> particles;
  std::vector<double> weights;             // normalised, same order as particles
  std::vector<TimedPose> trajectory;       // one pose per scan processed
  std::vector<Eigen::Vector2f> scanWorld;  // current scan endpoints, world frame
  StepStats last;
};

using SnapshotPtr = std::shared_ptr<const Snapshot>;

}  // namespace pfslam
