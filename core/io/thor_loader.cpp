#include "io/thor_loader.h"

#include <matio.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <map>
#include <numbers>
#include <regex>

#include "common/error.h"
#include "geometry/angle.h"
#include "io/load_options.h"
#include "io/mat_reader.h"
#include "io/quoted_path.h"

namespace pfslam {
namespace {

namespace fs = std::filesystem;

// "train_lidar0.mat" → prefix "train_", kind "lidar", number "0".
const std::regex& thorFileRegex() {
  static const std::regex re(R"((\w*?)(lidar|joint)(\d+)\.mat)");
  return re;
}

struct ThorFiles {
  fs::path lidar, joint;
  std::string key;  // "train_0"
};

// The lidar/joint file pairs of a folder, by prefix + number.
std::map<std::string, ThorFiles> thorFiles(const fs::path& folder) {
  std::map<std::string, ThorFiles> out;
  std::error_code ec;
  for (const auto& e : fs::directory_iterator(folder, ec)) {
    std::smatch m;
    const std::string n = e.path().filename().string();
    if (!std::regex_match(n, m, thorFileRegex())) continue;
    const std::string key = m[1].str() + m[3].str();
    ThorFiles& f = out[key];
    f.key = key;
    (m[2] == "lidar" ? f.lidar : f.joint) = e.path();
  }
  return out;
}

ThorFiles resolveFiles(const std::string& path) {
  std::error_code ec;
  std::smatch m;
  const std::string n = fs::path(path).filename().string();
  const bool isFile = fs::is_regular_file(path, ec) && std::regex_match(n, m, thorFileRegex());
  const fs::path folder = isFile ? fs::path(path).parent_path() : fs::path(path);
  const auto all = thorFiles(folder);
  if (isFile) return all.at(m[1].str() + m[3].str());
  if (all.empty()) {
    throw DataError(quotedPath(path) + ": no train_lidarN.mat or train_jointN.mat found");
  }
  if (all.size() > 1) {
    throw DataError(quotedPath(path) + ": holds several THOR runs (" + all.begin()->first + ", " +
                    all.rbegin()->first + "); pass one of their .mat files");
  }
  return all.begin()->second;
}

void requireNonDecreasing(const std::vector<double>& t, const std::string& where) {
  for (std::size_t k = 0; k < t.size(); ++k) {
    if (!std::isfinite(t[k]))
      throw DataError(where + ": time stamp " + std::to_string(k) + " is not finite");
    if (k > 0 && t[k] < t[k - 1]) {
      throw DataError(where + ": time stamp " + std::to_string(k) + " (" + std::to_string(t[k]) +
                      ") is earlier than the previous one; expected non-decreasing time stamps");
    }
  }
}

void loadJoints(const fs::path& file, Dataset& d) {
  const MatFile mat(file);
  const MatMatrix a = matrixOf(mat.read("head_angles").get(), mat.where("head_angles"));
  const MatMatrix ts = matrixOf(mat.read("ts").get(), mat.where("ts"));
  if (a.rows != 2) {
    throw DataError(mat.where("head_angles") + ": expected shape (2, N), got (" +
                    std::to_string(a.rows) + ", " + std::to_string(a.cols) + ")");
  }
  if (ts.size() != a.cols || std::min(ts.rows, ts.cols) != 1) {
    throw DataError(mat.where("ts") + ": expected shape (1, " + std::to_string(a.cols) +
                    ") like head_angles, got (" + std::to_string(ts.rows) + ", " +
                    std::to_string(ts.cols) + ")");
  }
  requireNonDecreasing(ts.values, mat.where("ts"));
  d.joints.resize(a.cols);
  for (std::size_t k = 0; k < a.cols; ++k) {
    if (!std::isfinite(a.at(0, k)) || !std::isfinite(a.at(1, k))) {
      throw DataError(mat.where("head_angles") + ": column " + std::to_string(k) +
                      " is not finite");
    }
    d.joints[k] = {ts.values[k], {a.at(0, k), a.at(1, k)}};
  }
}

// Field `name` of struct `s` at element `index`, or null. Looked up by index through
// Mat_VarGetStructFieldnames: a corrupt file can leave a field name null, and
// libmatio's own by-name lookup then reads address 0 (found by fuzz_mat).
const matvar_t* structField(const matvar_t* s, const char* name, std::size_t index) {
  auto* v = const_cast<matvar_t*>(s);
  if (v->data == nullptr) return nullptr;
  char* const* names = Mat_VarGetStructFieldnames(v);
  if (names == nullptr) return nullptr;
  const unsigned n = Mat_VarGetNumberOfFields(v);
  for (unsigned f = 0; f < n; ++f) {
    if (names[f] != nullptr && std::strcmp(names[f], name) == 0)
      return Mat_VarGetStructFieldByIndex(v, f, index);
  }
  return nullptr;
}

// Field `name` of element `i` of the `lidar` variable (struct array or cell of structs).
const matvar_t* lidarField(const matvar_t* lidar, std::size_t i, const char* name) {
  if (lidar->class_type == MAT_C_CELL) {
    const matvar_t* cell = Mat_VarGetCell(const_cast<matvar_t*>(lidar), static_cast<int>(i));
    if (cell == nullptr || cell->class_type != MAT_C_STRUCT) return nullptr;
    return structField(cell, name, 0);
  }
  return structField(lidar, name, i);
}

std::size_t valueCount(const matvar_t* v) {
  std::size_t n = 1;
  for (int r = 0; r < v->rank; ++r) n *= v->dims[r];
  return n;
}

Scan scanFromRow(const MatMatrix& m, double t, const std::string& where) {
  if (m.size() != ThorLoader::kBeams) {
    throw DataError(where + ": expected 1×" + std::to_string(ThorLoader::kBeams) + " ranges, got " +
                    std::to_string(m.rows) + "×" + std::to_string(m.cols));
  }
  Scan s;
  s.t = t;
  s.angleMin = static_cast<float>(degToRad(-135.0));
  s.angleIncrement = static_cast<float>(degToRad(0.25));
  s.rangeMin = 0.1F;
  s.rangeMax = 30.0F;
  s.ranges.resize(ThorLoader::kBeams);
  for (std::size_t b = 0; b < ThorLoader::kBeams; ++b) {
    const double r = m.values[b];
    if (r < 0.0) throw DataError(where + ": beam " + std::to_string(b) + " is a negative range");
    s.ranges[b] = static_cast<float>(r);
  }
  return s;
}

Pose2 poseFromRow(const MatMatrix& m, const std::string& where) {
  if (m.size() != 3) throw DataError(where + ": expected 1×3 [x y theta]");
  for (double v : m.values) {
    if (!std::isfinite(v)) throw DataError(where + ": not finite");
  }
  return {m.values[0], m.values[1], m.values[2]};
}

void loadLidar(const fs::path& file, Dataset& d, const ProgressFn& progress,
               const std::stop_token& stop) {
  const MatFile mat(file);
  const auto lidar = mat.read("lidar");
  const std::string where = mat.where("lidar");
  if (lidar->class_type != MAT_C_STRUCT && lidar->class_type != MAT_C_CELL) {
    throw DataError(where + ": expected a struct array (or cell array of structs)");
  }
  const std::size_t n = valueCount(lidar.get());
  Pose2 odom;
  d.scans.reserve(n);
  for (std::size_t i = 0; i < n; ++i) {
    if ((i & 255) == 0 && !reportProgress(progress, stop, i, n)) throw Cancelled();
    const std::string at = where + " element " + std::to_string(i + 1);
    const MatMatrix t = matrixOf(lidarField(lidar.get(), i, "t"), at + " field 't'");
    if (t.size() != 1) throw DataError(at + " field 't': expected a scalar");
    Scan s = scanFromRow(matrixOf(lidarField(lidar.get(), i, "scan"), at + " field 'scan'"),
                         t.values[0], at + " field 'scan'");
    if (const matvar_t* dp = lidarField(lidar.get(), i, "delta_pose")) {
      const Pose2 delta =
          poseFromRow(matrixOf(dp, at + " field 'delta_pose'"), at + " field 'delta_pose'");
      odom = {odom.x + delta.x, odom.y + delta.y, odom.theta + delta.theta};
    } else {
      odom = poseFromRow(
          matrixOf(lidarField(lidar.get(), i, "pose"), at + " field 'delta_pose' or 'pose'"),
          at + " field 'pose'");
    }
    s.odometry = odom;
    d.odometry.push_back({s.t, odom, 0.0, 0.0});
    d.scans.push_back(std::move(s));
  }
  std::vector<double> times(d.scans.size());
  std::transform(d.scans.begin(), d.scans.end(), times.begin(), [](const Scan& s) { return s.t; });
  requireNonDecreasing(times, where + " field 't'");
}

// Head angles of the joint sample nearest in time to each scan.
void joinHeadAngles(Dataset& d) {
  if (d.joints.empty()) return;
  for (Scan& s : d.scans) {
    const auto it = std::lower_bound(d.joints.begin(), d.joints.end(), s.t,
                                     [](const JointSample& j, double t) { return j.t < t; });
    std::size_t k = static_cast<std::size_t>(it - d.joints.begin());
    if (k == d.joints.size() || (k > 0 && s.t - d.joints[k - 1].t <= d.joints[k].t - s.t)) --k;
    s.head = d.joints[k].angles;
  }
}

void fillThorRobot(RobotModel& r) {
  r.name = "thor";
  r.motionSource = MotionSource::Odometry;
  r.bodyHeight = ThorLoader::kBodyHeight;
  r.headAboveBody = ThorLoader::kHeadAboveBody;
  r.lidarAboveHead = ThorLoader::kLidarAboveHead;
  r.lidarToBody = Eigen::Isometry3d::Identity();
  r.lidarToBody.translation().z() = ThorLoader::kHeadAboveBody + ThorLoader::kLidarAboveHead;
}

}  // namespace

int ThorLoader::canRead(const std::string& path) const {
  std::error_code ec;
  const std::string n = fs::path(path).filename().string();
  if (fs::is_regular_file(path, ec)) return std::regex_match(n, thorFileRegex()) ? 55 : 0;
  if (!fs::is_directory(path, ec)) return 0;
  return thorFiles(path).empty() ? 0 : 60;
}

Dataset ThorLoader::load(const std::string& path, const LoadOptions& options,
                         const ProgressFn& progress, std::stop_token stop) const {
  validateLoadOptions(options);
  const ThorFiles files = resolveFiles(path);
  Dataset d;
  d.name = "thor-" + files.key;
  d.format = name();
  d.sourcePath = path;
  fillThorRobot(d.robot);
  std::string missing;
  if (!files.joint.empty()) {
    loadJoints(files.joint, d);
  } else {
    missing = "joint";
  }
  if (!files.lidar.empty()) {
    loadLidar(files.lidar, d, progress, stop);
  } else {
    missing += (missing.empty() ? "" : ",") + std::string("lidar");
  }
  joinHeadAngles(d);
  d.metadata["missing_streams"] = missing;
  d.metadata["body_origin"] = "centre of mass, 0.93 m above the ground";
  applyLoadOptions(d, options);
  reportProgress(progress, stop, 1, 1);
  return d;
}

}  // namespace pfslam
