#pragma once
// Writes a dataset in the UCSD ECE276A folder format (data README, ucsd_pr2/), so that
// the ECE276A loader reads it back:
//   Encoders<N>.npz  counts int16 (4, n) Fortran order, rows [FR, FL, RR, RL]; time_stamps
//   Imu<N>.npz       angular_velocity (3, n) rad/s, linear_acceleration (3, n) in g
//                    (9.80665 m/s²); time_stamps
//   Hokuyo<N>.npz    angle_min, angle_max, angle_increment, range_min, range_max scalars;
//                    ranges float32 (beams, n); time_stamps
//   Kinect<N>.npz    disparity_time_stamps, rgb_time_stamps
//   dataRGBD/RGB<N>/rgb<N>_<k>.png, dataRGBD/Disparity<N>/disparity<N>_<k>.png (k from 1)
// plus, when the dataset has ground truth (core/sim/README.md):
//   groundtruth.tum, true_occupancy.png, true_floor.png, groundtruth.json.
// Per-side ticks (the loader's (FL + RL)/2, (FR + RR)/2) are split into two integer
// wheel counts whose mean they are; every file is written atomically.
#include <cstddef>
#include <filesystem>
#include <functional>
#include <map>
#include <stop_token>
#include <string>

#include "common/progress.h"
#include "data/dataset.h"
#include "sim/rgbd_renderer.h"

namespace pfslam::sim {

struct Ece276aWriteOptions {
  int number = 20;  // the dataset number N in the file names
};

// Supplies the images of RGB-D frame `index` (time stamp t) when the dataset does not
// hold them in memory.
using RgbdImageSource = std::function<RgbdImages(std::size_t index, double t)>;

// Writes `d` into `folder` (created when missing). Throws Error/DataError naming the
// file or stream that cannot be written (e.g. ticks beyond int16, no RGB-D images);
// Cancelled when asked to stop. Progress counts RGB-D frames.
void writeEce276aFolder(const Dataset& d, const std::filesystem::path& folder,
                        const Ece276aWriteOptions& options, const RgbdImageSource& images = {},
                        const ProgressFn& progress = {}, std::stop_token stop = {});

// Writes the ground-truth files (groundtruth.tum/.json, true_occupancy.png,
// true_floor.png) of `gt` into `folder`.
void writeGroundTruth(const GroundTruth& gt, const std::filesystem::path& folder,
                      const std::map<std::string, std::string>& metadata);

}  // namespace pfslam::sim
