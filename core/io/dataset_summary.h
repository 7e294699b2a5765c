#pragma once
// A summary of a loaded dataset for `pfslam info` and the GUI's dataset panel: each
// stream's count, rate and time span, the LiDAR geometry and the calibration.
#include <string>
#include <utility>
#include <vector>

#include <nlohmann/json.hpp>

#include "data/dataset.h"

namespace pfslam {

struct StreamSummary {
  std::string name;  // "scans", "wheel_ticks", "imu", "fog", "odometry", "joints", "rgbd", "stereo"
  std::size_t count = 0;
  double startTime = 0.0, endTime = 0.0;  // dataset clock, s
  double rateHz = 0.0;                    // (count − 1) / span; 0 when undefined
};

struct LidarSummary {
  std::size_t beams = 0;  // of the first scan
  double fovDeg = 0.0;    // (beams − 1) · increment
  double angleMinDeg = 0.0;
  double rangeMin = 0.0, rangeMax = 0.0;  // m
  double validFraction = 0.0;             // valid beams / all beams over every scan
};

struct DatasetSummary {
  std::string name, format, source;
  double startTime = 0.0, endTime = 0.0;
  std::vector<StreamSummary> streams;  // non-empty streams only
  std::optional<LidarSummary> lidar;
  // Calibration facts as (label, value) pairs, in display order.
  std::vector<std::pair<std::string, std::string>> calibration;
  std::map<std::string, std::string> metadata;
};

DatasetSummary summarizeDataset(const Dataset& dataset);
// Human-readable multi-line text.
std::string summaryText(const DatasetSummary& summary);
nlohmann::json summaryJson(const DatasetSummary& summary);

}  // namespace pfslam
