#include "io/kaist_loader.h"

#include <algorithm>
#include <cmath>
#include <map>
#include <numbers>

#include <opencv2/core/persistence.hpp>

#include "common/error.h"
#include "geometry/angle.h"
#include "io/compressed_file.h"
#include "io/kaist_param.h"
#include "io/load_options.h"
#include "io/quoted_path.h"
#include "io/stamped_csv.h"
#include "io/text_tokens.h"

namespace pfslam {
namespace {

namespace fs = std::filesystem;

std::string readText(const fs::path& p) {
  return readDecompressed(p);
}

cv::Mat yamlMatrix(const cv::FileStorage& fsYaml, const char* key, int rows, int cols,
                   const fs::path& file) {
  // The declared size is checked before OpenCV reads the matrix: cv::FileNode >> Mat
  // allocates rows × cols first (a fuzzed KAIST YAML declared rows 0x37ffffffe, a 48 GB
  // cv::Mat::create; fuzz_kaist_folder).
  const cv::FileNode node = fsYaml[key];
  const auto declared = [&](const char* dim) {
    return node.isMap() && node[dim].isInt() ? static_cast<int>(node[dim]) : -1;
  };
  if (declared("rows") != rows || declared("cols") != cols ||
      node["data"].size() != std::size_t(rows * cols)) {
    throw DataError(quotedPath(file) + ": '" + key + "' expected a " + std::to_string(rows) + "×" +
                    std::to_string(cols) + " opencv-matrix with " + std::to_string(rows * cols) +
                    " values, got rows " + std::to_string(declared("rows")) + ", cols " +
                    std::to_string(declared("cols")) + ", " + std::to_string(node["data"].size()) +
                    " values");
  }
  cv::Mat m;
  node >> m;
  if (m.rows != rows || m.cols != cols) {
    throw DataError(quotedPath(file) + ": '" + key + "' expected a " + std::to_string(rows) + "×" +
                    std::to_string(cols) + " opencv-matrix, got " + std::to_string(m.rows) + "×" +
                    std::to_string(m.cols));
  }
  m.convertTo(m, CV_64F);
  return m;
}

struct CameraYaml {
  cv::Mat K, D, R, P;
  int width = 0, height = 0;
};

CameraYaml readCameraYaml(const fs::path& file) {
  if (!fs::is_regular_file(file))
    throw DataError("cannot open " + quotedPath(file) + ": no such file");
  CameraYaml c;
  try {
    cv::FileStorage f(file.string(), cv::FileStorage::READ);
    if (!f.isOpened()) throw DataError(quotedPath(file) + ": not an OpenCV YAML file");
    f["image_width"] >> c.width;
    f["image_height"] >> c.height;
    c.K = yamlMatrix(f, "camera_matrix", 3, 3, file);
    c.D = yamlMatrix(f, "distortion_coefficients", 1, 5, file);
    c.R = yamlMatrix(f, "rectification_matrix", 3, 3, file);
    c.P = yamlMatrix(f, "projection_matrix", 3, 4, file);
  } catch (const DataError&) {
    throw;
  } catch (const cv::Exception& e) {
    throw DataError(quotedPath(file) + ": malformed OpenCV YAML: " + e.msg);
  } catch (const std::exception& e) {
    // OpenCV's YAML parser also lets std::length_error out of some corrupt files (found
    // by fuzz_kaist_folder: a key written ":aadt" inside a matrix).
    throw DataError(quotedPath(file) + ": malformed OpenCV YAML: " + e.what());
  }
  if (c.width <= 0 || c.height <= 0) {
    throw DataError(quotedPath(file) + ": expected positive image_width and image_height");
  }
  return c;
}

StereoCalibration readStereo(const fs::path& param) {
  const CameraYaml l = readCameraYaml(param / "left_camera.yaml");
  const CameraYaml r = readCameraYaml(param / "right_camera.yaml");
  if (l.width != r.width || l.height != r.height) {
    throw DataError(quotedPath(param / "right_camera.yaml") +
                    ": image size differs from left_camera.yaml");
  }
  StereoCalibration s{l.K, l.D, l.R, l.P, r.K, r.D, r.R, r.P, l.width, l.height, 0.0};
  const fs::path baseline = param / "stereo_param.txt";
  s.baseline = parseKaistBaseline(readText(baseline), baseline.string());
  return s;
}

KaistExtrinsic extrinsic(const fs::path& param, const char* file) {
  const fs::path p = param / file;
  return parseKaistExtrinsic(readText(p), p.string());
}

KaistLidarParams lidarParams(const fs::path& param) {
  const fs::path p = param / "lidar_param.txt";
  return parseKaistLidar(readText(p), p.string());
}

void loadEncoder(const fs::path& file, Dataset& d) {
  const StampedCsv csv = parseStampedCsv(readText(file), file.string(), 2);
  d.wheelTicks.resize(csv.times.size());
  for (std::size_t k = 0; k < csv.times.size(); ++k) {
    if (!std::isfinite(csv.at(k, 0)) || !std::isfinite(csv.at(k, 1))) {
      throw DataError(file.string() + ": row " + std::to_string(k + 1) + ": counts must be finite");
    }
    // Cumulative counts → increments since the previous reading (0 for the first).
    const double dl = k > 0 ? csv.at(k, 0) - csv.at(k - 1, 0) : 0.0;
    const double dr = k > 0 ? csv.at(k, 1) - csv.at(k - 1, 1) : 0.0;
    d.wheelTicks[k] = {csv.times[k], dl, dr};
  }
}

void loadFog(const fs::path& file, Dataset& d) {
  const StampedCsv csv = parseStampedCsv(readText(file), file.string(), 3);
  d.fog.resize(csv.times.size());
  for (std::size_t k = 0; k < csv.times.size(); ++k) {
    const Eigen::Vector3d v(csv.at(k, 0), csv.at(k, 1), csv.at(k, 2));
    if (!v.allFinite()) {
      throw DataError(file.string() + ": row " + std::to_string(k + 1) + ": deltas must be finite");
    }
    d.fog[k] = {csv.times[k], v};
  }
}

void loadLidar(const fs::path& file, const KaistLidarParams& lp, Dataset& d) {
  const std::size_t n = lp.beams();
  const StampedCsv csv = parseStampedCsv(readText(file), file.string(), n);
  d.scans.resize(csv.times.size());
  const float start = static_cast<float>(degToRad(lp.startDeg));
  const float step =
      static_cast<float>(degToRad((lp.endDeg - lp.startDeg) / static_cast<double>(n - 1)));
  for (std::size_t k = 0; k < csv.times.size(); ++k) {
    Scan& s = d.scans[k];
    s.t = csv.times[k];
    s.angleMin = start;
    s.angleIncrement = step;
    s.rangeMin = 1e-3F;
    s.rangeMax = static_cast<float>(lp.maxRange);
    s.ranges.resize(n);
    for (std::size_t b = 0; b < n; ++b) {
      const double r = csv.at(k, b);
      if (r < 0.0) {
        throw DataError(file.string() + ": row " + std::to_string(k + 1) + ", beam " +
                        std::to_string(b) + ": negative range");
      }
      s.ranges[b] = r == 0.0 ? std::numeric_limits<float>::infinity() : static_cast<float>(r);
    }
  }
}

// Stereo pairs: left images with a right image of the same time stamp name.
void loadStereo(const fs::path& folder, Dataset& d) {
  std::vector<std::pair<std::int64_t, fs::path>> left;
  std::error_code ec;
  for (const auto& e : fs::directory_iterator(folder / "stereo_left", ec)) {
    std::int64_t ns = 0;
    if (e.path().extension() == ".png" && parseInteger(e.path().stem().string(), ns)) {
      left.emplace_back(ns, e.path());
    }
  }
  std::sort(left.begin(), left.end());
  std::size_t unmatched = 0;
  for (const auto& [ns, path] : left) {
    const fs::path right = folder / "stereo_right" / path.filename();
    if (!fs::exists(right, ec)) {
      ++unmatched;
      continue;
    }
    StereoFrame f;
    f.t = static_cast<double>(ns) * 1e-9;
    f.leftPath = path.string();
    f.rightPath = right.string();
    d.stereo.push_back(std::move(f));
  }
  d.metadata["kaist.stereo_left_without_right"] = std::to_string(unmatched);
}

fs::path kaistRoot(const std::string& path) {
  fs::path p(path);
  if (p.filename() == "sensor_data" || p.filename() == "param") p = p.parent_path();
  return p;
}

}  // namespace

RobotModel readKaistCalibration(const fs::path& param,
                                std::map<std::string, std::string>* metadata) {
  const fs::path encFile = param / "EncoderParameter.txt";
  const KaistEncoderParams enc = parseKaistEncoder(readText(encFile), encFile.string());
  RobotModel r;
  r.name = "kaist-car";
  r.motionSource = MotionSource::WheelsAndGyro;
  r.metresPerTickLeft = std::numbers::pi * enc.leftDiameter / enc.resolution;
  r.metresPerTickRight = std::numbers::pi * enc.rightDiameter / enc.resolution;
  r.trackWidth = enc.wheelBase;
  const KaistExtrinsic lidar = extrinsic(param, "Vehicle2Lidar.txt");
  const KaistExtrinsic fog = extrinsic(param, "Vehicle2FOG.txt");
  const KaistExtrinsic stereo = extrinsic(param, "Vehicle2Stereo.txt");
  r.lidarToBody = lidar.sensorToVehicle;
  r.stereoToBody = stereo.sensorToVehicle;
  r.stereo = readStereo(param);
  const KaistLidarParams lp = lidarParams(param);
  if (metadata != nullptr) {
    auto& m = *metadata;
    const Eigen::Vector3d ft = fog.sensorToVehicle.translation();
    m["kaist.fog_to_vehicle_t"] =
        std::to_string(ft.x()) + " " + std::to_string(ft.y()) + " " + std::to_string(ft.z());
    m["kaist.encoder_resolution"] = std::to_string(enc.resolution);
    m["lidar.fov_deg"] = std::to_string(lp.fovDeg);
    m["lidar.beams"] = std::to_string(lp.beams());
  }
  return r;
}

int KaistLoader::canRead(const std::string& path) const {
  std::error_code ec;
  const fs::path root = kaistRoot(path);
  if (!fs::is_directory(root, ec)) return 0;
  if (fs::exists(root / "param" / "EncoderParameter.txt", ec)) return 65;
  return fs::exists(root / "sensor_data" / "encoder.csv", ec) ? 40 : 0;
}

Dataset KaistLoader::load(const std::string& path, const LoadOptions& options,
                          const ProgressFn& progress, std::stop_token stop) const {
  validateLoadOptions(options);
  const fs::path root = kaistRoot(path);
  const fs::path param = root / "param";
  std::error_code ec;
  if (!fs::is_directory(param, ec)) {
    throw DataError(quotedPath(root) + ": expected a param/ folder with the KAIST calibration");
  }
  Dataset d;
  d.name = "kaist-" + root.filename().string();
  d.format = name();
  d.sourcePath = root.string();
  d.robot = readKaistCalibration(param, &d.metadata);
  const KaistLidarParams lp = lidarParams(param);
  const fs::path data = root / "sensor_data";
  std::string missing;
  std::size_t done = 0;
  const auto stream = [&](const char* label, const fs::path& file, auto&& fn) {
    if (!reportProgress(progress, stop, done++, 4)) throw Cancelled();
    if (fs::exists(file, ec)) {
      fn();
    } else {
      missing += (missing.empty() ? "" : ",") + std::string(label);
    }
  };
  stream("encoder", data / "encoder.csv", [&] { loadEncoder(data / "encoder.csv", d); });
  stream("fog", data / "fog.csv", [&] { loadFog(data / "fog.csv", d); });
  stream("lidar", data / "lidar.csv", [&] { loadLidar(data / "lidar.csv", lp, d); });
  const fs::path images = root / "stereo_images";
  stream("stereo", images / "stereo_left", [&] { loadStereo(images, d); });
  if (d.wheelTicks.empty() && d.fog.empty() && d.scans.empty() && d.stereo.empty()) {
    throw DataError(quotedPath(root) +
                    ": calibration found but no sensor streams (expected sensor_data/encoder.csv, "
                    "fog.csv, lidar.csv or stereo_images/)");
  }
  d.metadata["missing_streams"] = missing;
  applyLoadOptions(d, options);
  reportProgress(progress, stop, 4, 4);
  return d;
}

}  // namespace pfslam
