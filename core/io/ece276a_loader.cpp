#include "io/ece276a_loader.h"

#include <algorithm>
#include <bit>
#include <cmath>
#include <cstring>
#include <regex>
#include <set>

#include "common/error.h"
#include "io/ground_truth_reader.h"
#include "io/load_options.h"
#include "io/npz_reader.h"
#include "io/quoted_path.h"

namespace pfslam {
namespace {

namespace fs = std::filesystem;

const std::regex& streamFileRegex() {
  static const std::regex re(R"((Encoders|Imu|Hokuyo|Kinect)(\d+)\.npz)");
  return re;
}

// Dataset numbers of the stream files in `folder`.
std::set<int> datasetNumbers(const fs::path& folder) {
  std::set<int> numbers;
  std::error_code ec;
  for (const auto& entry : fs::directory_iterator(folder, ec)) {
    std::smatch m;
    const std::string name = entry.path().filename().string();
    if (std::regex_match(name, m, streamFileRegex())) numbers.insert(std::stoi(m[2].str()));
  }
  return numbers;
}

struct Source {
  fs::path folder;
  int number = 0;
  fs::path file(const std::string& stream) const {
    return folder / (stream + std::to_string(number) + ".npz");
  }
};

Source resolveSource(const std::string& path) {
  std::error_code ec;
  Source s;
  std::smatch m;
  const std::string filename = fs::path(path).filename().string();
  if (fs::is_regular_file(path, ec) && std::regex_match(filename, m, streamFileRegex())) {
    s.folder = fs::path(path).parent_path();
    s.number = std::stoi(m[2].str());
    return s;
  }
  s.folder = path;
  const std::set<int> numbers = datasetNumbers(s.folder);
  if (numbers.empty()) {
    throw DataError(quotedPath(path) +
                    ": no EncodersNN.npz, ImuNN.npz, HokuyoNN.npz or KinectNN.npz found");
  }
  if (numbers.size() > 1) {
    throw DataError(quotedPath(path) + ": holds several datasets (" +
                    std::to_string(*numbers.begin()) + ", " + std::to_string(*numbers.rbegin()) +
                    "); pass one of its files, e.g. Encoders" + std::to_string(*numbers.begin()) +
                    ".npz");
  }
  s.number = *numbers.begin();
  return s;
}

// Time stamps: 1-D of length n (n < 0: any), finite and non-decreasing.
std::vector<double> readTimes(const NpzReader& npz, const std::string& name, long n) {
  const NpyArray a = npz.read(name);
  a.requireType({NpyType::Float64, NpyType::Float32, NpyType::Int64});
  a.requireShape({n});
  std::vector<double> t = a.toDouble();
  for (std::size_t k = 0; k < t.size(); ++k) {
    if (!std::isfinite(t[k])) {
      throw DataError(a.where() + ": time stamp " + std::to_string(k) + " is not finite");
    }
    if (k > 0 && t[k] < t[k - 1]) {
      throw DataError(a.where() + ": time stamp " + std::to_string(k) + " (" +
                      std::to_string(t[k]) + ") is earlier than the previous one (" +
                      std::to_string(t[k - 1]) + "); expected non-decreasing time stamps");
    }
  }
  return t;
}

// A (rows, N) array of finite values in C order.
std::vector<double> readMatrix(const NpzReader& npz, const std::string& name, long rows,
                               std::initializer_list<NpyType> types, std::size_t& n) {
  const NpyArray a = npz.read(name);
  a.requireType(types);
  n = a.requireShape({rows, -1})[1];
  std::vector<double> v = a.toDouble();
  for (std::size_t k = 0; k < v.size(); ++k) {
    if (!std::isfinite(v[k])) {
      throw DataError(a.where() + ": element (" + std::to_string(k / n) + ", " +
                      std::to_string(k % n) + ") is not finite");
    }
  }
  return v;
}

void loadEncoders(const fs::path& file, Dataset& d) {
  const NpzReader npz(file);
  std::size_t n = 0;
  const std::vector<double> c =
      readMatrix(npz, "counts", 4, {NpyType::Int16, NpyType::Int32, NpyType::Int64}, n);
  const std::vector<double> t = readTimes(npz, "time_stamps", static_cast<long>(n));
  d.wheelTicks.resize(n);
  for (std::size_t k = 0; k < n; ++k) {
    // Rows [FR, FL, RR, RL]: left = (FL + RL)/2, right = (FR + RR)/2.
    d.wheelTicks[k] = {t[k], 0.5 * (c[n + k] + c[3 * n + k]), 0.5 * (c[k] + c[2 * n + k])};
  }
}

void loadImu(const fs::path& file, Dataset& d) {
  const NpzReader npz(file);
  std::size_t n = 0, m = 0;
  const auto floats = {NpyType::Float64, NpyType::Float32};
  const std::vector<double> w = readMatrix(npz, "angular_velocity", 3, floats, n);
  const std::vector<double> a = readMatrix(npz, "linear_acceleration", 3, floats, m);
  if (m != n) {
    throw DataError(quotedPath(file) + " array 'linear_acceleration': expected shape (3, " +
                    std::to_string(n) + ") like 'angular_velocity', got (3, " + std::to_string(m) +
                    ")");
  }
  const std::vector<double> t = readTimes(npz, "time_stamps", static_cast<long>(n));
  d.imu.resize(n);
  for (std::size_t k = 0; k < n; ++k) {
    ImuSample& s = d.imu[k];
    s.t = t[k];
    s.angularVelocity = {w[k], w[n + k], w[2 * n + k]};
    s.linearAcceleration = Eigen::Vector3d(a[k], a[n + k], a[2 * n + k]) * Ece276aLoader::kGravity;
  }
}

struct ScanGeometry {
  double angleMin, angleMax, angleIncrement, rangeMin, rangeMax;
  std::size_t beams;
};

ScanGeometry readGeometry(const NpzReader& npz) {
  ScanGeometry g{};
  g.angleMin = npz.read("angle_min").scalar();
  g.angleMax = npz.read("angle_max").scalar();
  g.angleIncrement = npz.read("angle_increment").scalar();
  g.rangeMin = npz.read("range_min").scalar();
  g.rangeMax = npz.read("range_max").scalar();
  const double span = (g.angleMax - g.angleMin) / g.angleIncrement;
  if (!std::isfinite(span) || span < 0.0 || span > 1e5 || !(g.rangeMax > g.rangeMin)) {
    throw DataError(quotedPath(npz.path()) +
                    ": expected angle_min < angle_max, angle_increment > 0, range_min < range_max");
  }
  g.beams = static_cast<std::size_t>(std::lround(span)) + 1;
  return g;
}

void loadHokuyo(const fs::path& file, Dataset& d) {
  const NpzReader npz(file);
  const ScanGeometry g = readGeometry(npz);
  const NpyArray r = npz.read("ranges");
  r.requireType({NpyType::Float32, NpyType::Float64});
  const std::size_t n = r.requireShape({static_cast<long>(g.beams), -1})[1];
  const std::vector<double> t = readTimes(npz, "time_stamps", static_cast<long>(n));
  // Element (beam, k) in C order: read in place when stored as NumPy writes it
  // (little-endian float32, C order), else from one converted copy.
  const bool inPlace = r.type() == NpyType::Float32 && !r.header().fortranOrder &&
                       !r.header().bigEndian && std::endian::native == std::endian::little;
  const std::vector<float> converted = inPlace ? std::vector<float>() : r.toFloat();
  const auto range = [&](std::size_t i) {
    if (!inPlace) return converted[i];
    float x;
    std::memcpy(&x, r.data() + i * sizeof(float), sizeof(float));
    return x;
  };
  d.scans.resize(n);
  for (std::size_t k = 0; k < n; ++k) {
    Scan& s = d.scans[k];
    s.t = t[k];
    s.angleMin = static_cast<float>(g.angleMin);
    s.angleIncrement = static_cast<float>(g.angleIncrement);
    s.rangeMin = static_cast<float>(g.rangeMin);
    s.rangeMax = static_cast<float>(g.rangeMax);
    s.ranges.resize(g.beams);
  }
  // Scan k is column k of the (beams, n) matrix: gathered 16 scans at a time, so that
  // each cache line of a matrix row is used whole.
  constexpr std::size_t kBlock = 16;
  for (std::size_t k0 = 0; k0 < n; k0 += kBlock) {
    const std::size_t k1 = std::min(n, k0 + kBlock);
    for (std::size_t b = 0; b < g.beams; ++b) {
      for (std::size_t k = k0; k < k1; ++k) {
        const float x = range(b * n + k);
        if (x < 0.0F) {
          throw DataError(r.where() + ": element (" + std::to_string(b) + ", " + std::to_string(k) +
                          ") is a negative range (" + std::to_string(x) + " m)");
        }
        d.scans[k].ranges[b] = x;
      }
    }
  }
}

// One frame per disparity image with the RGB image nearest in time; frames whose
// image files are absent are dropped (counted in metadata).
void loadKinect(const Source& src, Dataset& d) {
  const NpzReader npz(src.file("Kinect"));
  const std::vector<double> td = readTimes(npz, "disparity_time_stamps", -1);
  const std::vector<double> tr = readTimes(npz, "rgb_time_stamps", -1);
  d.metadata["ece276a.disparity_stamps"] = std::to_string(td.size());
  d.metadata["ece276a.rgb_stamps"] = std::to_string(tr.size());
  const std::string num = std::to_string(src.number);
  const fs::path rgbd = src.folder / "dataRGBD";
  std::size_t dropped = 0;
  for (std::size_t k = 0; k < td.size() && !tr.empty(); ++k) {
    const auto it = std::lower_bound(tr.begin(), tr.end(), td[k]);
    std::size_t m = static_cast<std::size_t>(it - tr.begin());
    if (m == tr.size() || (m > 0 && td[k] - tr[m - 1] <= tr[m] - td[k])) --m;
    RgbdFrame f;
    f.t = td[k];
    f.rgbTime = tr[m];
    f.disparityPath =
        (rgbd / ("Disparity" + num) / ("disparity" + num + "_" + std::to_string(k + 1) + ".png"))
            .string();
    f.rgbPath =
        (rgbd / ("RGB" + num) / ("rgb" + num + "_" + std::to_string(m + 1) + ".png")).string();
    std::error_code ec;
    if (fs::exists(f.disparityPath, ec) && fs::exists(f.rgbPath, ec)) {
      d.rgbd.push_back(std::move(f));
    } else {
      ++dropped;
    }
  }
  d.metadata["ece276a.rgbd_frames_without_images"] = std::to_string(dropped);
}

void fillRobot(RobotModel& r) {
  r.name = "ece276a-pr2";
  r.motionSource = MotionSource::WheelsAndGyro;
  r.metresPerTickLeft = r.metresPerTickRight = Ece276aLoader::kMetresPerTick;
  r.trackWidth = Ece276aLoader::kTrackWidth;
  r.lidarToBody = Eigen::Isometry3d::Identity();
  r.lidarToBody.translation() = Eigen::Vector3d(0.1509, 0.0, 0.514);
  // Camera (x forward, y left, z up) → body: yaw 0.021, pitch 0.36 (down), roll 0;
  // optical (z forward, x right, y down) → camera.
  const Eigen::Matrix3d cameraToBody = (Eigen::AngleAxisd(0.021, Eigen::Vector3d::UnitZ()) *
                                        Eigen::AngleAxisd(0.36, Eigen::Vector3d::UnitY()))
                                           .toRotationMatrix();
  Eigen::Matrix3d opticalToCamera;
  opticalToCamera << 0, 0, 1, -1, 0, 0, 0, -1, 0;
  Eigen::Isometry3d cam = Eigen::Isometry3d::Identity();
  cam.linear() = cameraToBody * opticalToCamera;
  cam.translation() = Eigen::Vector3d(0.18, 0.005, 0.36);
  r.depthCameraToBody = cam;
  // The data README's K = [585.05 0 242.94; 0 585.05 315.84; 0 0 1] lists the principal
  // point as (row, column); PinholeIntrinsics::cx is the column coordinate (pixel i =
  // column, as the course's sample code and core/texture/kinect_model.h read it).
  r.depthIntrinsics = PinholeIntrinsics{585.05, 585.05, 315.84, 242.94, 640, 480};
}

}  // namespace

int Ece276aLoader::canRead(const std::string& path) const {
  std::error_code ec;
  const std::string filename = fs::path(path).filename().string();
  if (fs::is_regular_file(path, ec)) return std::regex_match(filename, streamFileRegex()) ? 55 : 0;
  if (!fs::is_directory(path, ec)) return 0;
  return datasetNumbers(path).empty() ? 0 : 60;
}

Dataset Ece276aLoader::load(const std::string& path, const LoadOptions& options,
                            const ProgressFn& progress, std::stop_token stop) const {
  validateLoadOptions(options);
  const Source src = resolveSource(path);
  Dataset d;
  d.name = "ucsd-" + std::to_string(src.number);
  d.format = name();
  d.sourcePath = src.folder.string();
  fillRobot(d.robot);
  std::string missing;
  std::size_t done = 0;
  const auto stream = [&](const char* label, const char* file, auto&& fn) {
    if (!reportProgress(progress, stop, done++, 4)) throw Cancelled();
    std::error_code ec;
    if (fs::exists(src.file(file), ec)) {
      fn();
    } else {
      missing += (missing.empty() ? "" : ",") + std::string(label);
    }
  };
  stream("encoders", "Encoders", [&] { loadEncoders(src.file("Encoders"), d); });
  stream("imu", "Imu", [&] { loadImu(src.file("Imu"), d); });
  stream("lidar", "Hokuyo", [&] { loadHokuyo(src.file("Hokuyo"), d); });
  stream("kinect", "Kinect", [&] { loadKinect(src, d); });
  if (d.rgbd.empty() && missing.find("kinect") == std::string::npos) {
    missing += (missing.empty() ? "" : ",") + std::string("rgbd_images");
  }
  d.metadata["missing_streams"] = missing;
  d.metadata["body_origin"] = "floor below the robot centre, 0.149 m ahead of the rear axle";
  // Simulated folders (pfslam sim) carry their ground truth beside the streams; they are
  // named after their folder ("sim-1"), not after the course's "ucsd-<number>".
  d.groundTruth = readSimGroundTruth(src.folder);
  if (d.groundTruth) {
    const fs::path folder = src.folder.filename().empty() ? src.folder.parent_path() : src.folder;
    if (!folder.filename().empty()) d.name = folder.filename().string();
  }
  applyLoadOptions(d, options);
  reportProgress(progress, stop, 4, 4);
  return d;
}

}  // namespace pfslam
