#pragma once
// KAIST car (UCSD ECE276A 2021–22; data/README.md, kaist_car/): sensor_data/
// encoder.csv (ns, cumulative left/right counts → per-reading increments), fog.csv
// (ns, delta roll/pitch/yaw rad), lidar.csv (ns, 286 LMS511 ranges m, 0 = no return),
// stereo_images/stereo_left|stereo_right/<ns>.png (paths, loaded lazily), and param/
// calibration (encoder, Vehicle2{FOG,Lidar,Stereo}, lidar_param, stereo_param and the
// OpenCV left/right camera YAML files).
//
// Body frame = the KAIST vehicle frame; extrinsics are the Vehicle2X transforms
// (sensor → vehicle). LiDAR: beam i at Start angle + i·(End − Start)/(n − 1); a 0 range
// becomes +inf (no return), NaN stays (invalid), a negative range is a DataError.
// Encoder and FOG values must be finite. Missing streams are recorded in metadata
// "missing_streams"; param/ is required, and so is at least one stream.
#include <filesystem>

#include "data/robot_model.h"
#include "io/loader.h"

namespace pfslam {

// The calibration of param/ as a RobotModel (motionSource WheelsAndGyro, metres per
// tick π·diameter/resolution, wheel base, lidarToBody, stereoToBody, StereoCalibration).
// Throws DataError naming the file on any missing or malformed value.
RobotModel readKaistCalibration(const std::filesystem::path& paramFolder,
                                std::map<std::string, std::string>* metadata = nullptr);

class KaistLoader : public Loader {
 public:
  std::string name() const override { return "kaist"; }
  int canRead(const std::string& path) const override;
  Dataset load(const std::string& path, const LoadOptions& options, const ProgressFn& progress,
               std::stop_token stop) const override;
};

}  // namespace pfslam
