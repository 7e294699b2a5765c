#pragma once
// Parsers of the KAIST car calibration text files (data/README.md, kaist_car/param):
// lines "Key: v1 v2 … [(unit)]", e.g. "Encoder resolution: 4096",
// "R: 1 0 0 0 1 0 0 0 1", "Max range: 80 (meter)". Pure functions of the text
// (fuzzed in fuzz/fuzz_kaist_param.cpp); `where` names the file in messages.
#include <map>
#include <string>
#include <string_view>
#include <vector>

#include <Eigen/Core>
#include <Eigen/Geometry>

namespace pfslam {

// Numbers of each "Key: numbers" line (key as written, trimmed). Lines without ':'
// are prose and skipped; a value token that is neither a number nor a "(unit)" is a
// DataError naming `where`, the line and the token.
using KaistParams = std::map<std::string, std::vector<double>>;
KaistParams parseKaistParams(std::string_view text, const std::string& where);

// The `count` numbers of `key`; DataError naming `where` and the key otherwise.
std::vector<double> kaistValues(const KaistParams& p, const std::string& key, std::size_t count,
                                const std::string& where);

// Vehicle2X.txt: sensor → vehicle transform from R (row-major 3×3) and T (m); RPY in
// degrees is kept for display. R must be a rotation (orthonormal within 1e-3, det +1).
struct KaistExtrinsic {
  Eigen::Vector3d rpyDeg = Eigen::Vector3d::Zero();
  Eigen::Isometry3d sensorToVehicle = Eigen::Isometry3d::Identity();
};
KaistExtrinsic parseKaistExtrinsic(std::string_view text, const std::string& where);

struct KaistEncoderParams {
  double resolution = 0.0;                                          // ticks per revolution
  double leftDiameter = 0.0, rightDiameter = 0.0, wheelBase = 0.0;  // m
};
KaistEncoderParams parseKaistEncoder(std::string_view text, const std::string& where);

struct KaistLidarParams {
  double fovDeg = 0.0, startDeg = 0.0, endDeg = 0.0, resolutionDeg = 0.0, maxRange = 0.0;
  std::size_t beams() const;  // round(fov / resolution) + 1
};
KaistLidarParams parseKaistLidar(std::string_view text, const std::string& where);

// stereo_param.txt: the baseline, returned in metres.
double parseKaistBaseline(std::string_view text, const std::string& where);

}  // namespace pfslam
