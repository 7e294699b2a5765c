#include "sim/ece276a_writer.h"

#include <cmath>
#include <cstdint>
#include <limits>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>
#include <opencv2/imgcodecs.hpp>

#include "common/atomic_file.h"
#include "common/error.h"
#include "export/tum_writer.h"
#include "io/npz_writer.h"

namespace pfslam::sim {
namespace {

namespace fs = std::filesystem;
constexpr double kGravity = 9.80665;  // m/s² per g, as the ECE276A loader

template <typename Record>
std::vector<double> stamps(const std::vector<Record>& records) {
  std::vector<double> t;
  t.reserve(records.size());
  for (const Record& r : records) t.push_back(r.t);
  return t;
}

// Two int16 wheel counts (front, rear) whose mean is `perSide` ticks.
std::pair<std::int16_t, std::int16_t> splitSide(double perSide, std::size_t k) {
  const double twice = std::round(2.0 * perSide);
  if (std::abs(twice - 2.0 * perSide) > 1e-9 || std::abs(twice) > 2.0 * 32767.0) {
    throw DataError("encoder reading " + std::to_string(k) + ": " + std::to_string(perSide) +
                    " ticks per side cannot be written as two int16 wheel counts");
  }
  const auto sum = static_cast<long>(twice);
  const long rear = sum >= 0 ? sum / 2 : -((-sum + 1) / 2);  // floor(sum / 2)
  return {static_cast<std::int16_t>(sum - rear), static_cast<std::int16_t>(rear)};
}

void writeEncoders(const Dataset& d, const fs::path& file) {
  const std::size_t n = d.wheelTicks.size();
  std::vector<std::int16_t> counts(4 * n);  // Fortran order: element (row, k) at 4k + row
  for (std::size_t k = 0; k < n; ++k) {
    const auto [fr, rr] = splitSide(d.wheelTicks[k].right, k);
    const auto [fl, rl] = splitSide(d.wheelTicks[k].left, k);
    counts[4 * k + 0] = fr;
    counts[4 * k + 1] = fl;
    counts[4 * k + 2] = rr;
    counts[4 * k + 3] = rl;
  }
  NpzWriter npz;
  npz.addInt16("counts", counts, {4, n}, true);
  npz.addFloat64("time_stamps", stamps(d.wheelTicks), {n});
  npz.write(file);
}

void writeImu(const Dataset& d, const fs::path& file) {
  const std::size_t n = d.imu.size();
  std::vector<double> w(3 * n), a(3 * n);  // C order: element (axis, k) at axis·n + k
  for (std::size_t k = 0; k < n; ++k) {
    for (int axis = 0; axis < 3; ++axis) {
      w[axis * n + k] = d.imu[k].angularVelocity[axis];
      a[axis * n + k] = d.imu[k].linearAcceleration[axis] / kGravity;
    }
  }
  NpzWriter npz;
  npz.addFloat64("angular_velocity", w, {3, n});
  npz.addFloat64("linear_acceleration", a, {3, n});
  npz.addFloat64("time_stamps", stamps(d.imu), {n});
  npz.write(file);
}

void writeHokuyo(const Dataset& d, const fs::path& file) {
  const std::size_t n = d.scans.size();
  const Scan& s0 = d.scans.front();
  const std::size_t beams = s0.ranges.size();
  std::vector<float> ranges(beams * n);  // C order: element (beam, k) at beam·n + k
  for (std::size_t k = 0; k < n; ++k) {
    const Scan& s = d.scans[k];
    if (s.ranges.size() != beams || s.angleMin != s0.angleMin ||
        s.angleIncrement != s0.angleIncrement) {
      throw DataError("scan " + std::to_string(k) +
                      ": the ECE276A format needs every scan to share the first scan's beams");
    }
    for (std::size_t b = 0; b < beams; ++b) ranges[b * n + k] = s.ranges[b];
  }
  NpzWriter npz;
  npz.addScalar("angle_min", s0.angleMin);
  npz.addScalar("angle_max", s0.angle(beams - 1));
  npz.addScalar("angle_increment", s0.angleIncrement);
  npz.addScalar("range_min", s0.rangeMin);
  npz.addScalar("range_max", s0.rangeMax);
  npz.addFloat32("ranges", ranges, {beams, n});
  npz.addFloat64("time_stamps", stamps(d.scans), {n});
  npz.write(file);
}

void writePng(const fs::path& file, const cv::Mat& image) {
  std::vector<unsigned char> bytes;
  if (image.empty() || !cv::imencode(".png", image, bytes)) {
    throw Error("cannot encode the PNG image '" + file.string() + "'");
  }
  fs::create_directories(file.parent_path());
  writeFileAtomically(file,
                      std::string_view(reinterpret_cast<const char*>(bytes.data()), bytes.size()));
}

void writeKinect(const Dataset& d, const fs::path& folder, const std::string& num,
                 const RgbdImageSource& images, const ProgressFn& progress,
                 const std::stop_token& stop) {
  std::vector<double> td, tr;
  for (std::size_t k = 0; k < d.rgbd.size(); ++k) {
    if (!reportProgress(progress, stop, k, d.rgbd.size())) throw Cancelled();
    const RgbdFrame& f = d.rgbd[k];
    td.push_back(f.t);
    tr.push_back(f.rgbTime);
    RgbdImages im{f.disparity, f.rgb};
    if (im.disparity.empty() || im.rgb.empty()) {
      if (!images) throw DataError("RGB-D frame " + std::to_string(k) + ": no images to write");
      im = images(k, f.t);
    }
    const std::string index = std::to_string(k + 1);
    writePng(folder / "dataRGBD" / ("Disparity" + num) / ("disparity" + num + "_" + index + ".png"),
             im.disparity);
    writePng(folder / "dataRGBD" / ("RGB" + num) / ("rgb" + num + "_" + index + ".png"), im.rgb);
  }
  NpzWriter npz;
  npz.addFloat64("disparity_time_stamps", td, {td.size()});
  npz.addFloat64("rgb_time_stamps", tr, {tr.size()});
  npz.write(folder / ("Kinect" + num + ".npz"));
  reportProgress(progress, stop, d.rgbd.size(), d.rgbd.size());
}

}  // namespace

void writeGroundTruth(const GroundTruth& gt, const fs::path& folder,
                      const std::map<std::string, std::string>& metadata) {
  writeTumTrajectory(folder / "groundtruth.tum", gt.poses);
  writePng(folder / "true_occupancy.png", gt.occupancy);
  writePng(folder / "true_floor.png", gt.floorColour);
  nlohmann::json j;
  j["format"] = "pfslam-sim-groundtruth";
  j["version"] = 1;
  j["trajectory"] = "groundtruth.tum";
  j["occupancy"] = "true_occupancy.png";
  j["floor_colour"] = "true_floor.png";
  j["origin_x"] = gt.originX;
  j["origin_y"] = gt.originY;
  j["resolution"] = gt.resolution;
  j["raster"] =
      "row 0 at origin_y, rows grow with +y, columns with +x; occupancy 255 = "
      "occupied, 0 = free; floor colour BGR";
  nlohmann::json meta = nlohmann::json::object();
  for (const auto& [key, value] : metadata) meta[key] = value;
  j["metadata"] = meta;
  writeFileAtomically(folder / "groundtruth.json", j.dump(2) + "\n");
}

void writeEce276aFolder(const Dataset& d, const fs::path& folder,
                        const Ece276aWriteOptions& options, const RgbdImageSource& images,
                        const ProgressFn& progress, std::stop_token stop) {
  if (options.number < 0) throw ConfigError("ece276a writer: dataset number must be >= 0");
  std::error_code ec;
  fs::create_directories(folder, ec);
  if (ec) throw Error("cannot create the folder '" + folder.string() + "': " + ec.message());
  const std::string num = std::to_string(options.number);
  if (!d.wheelTicks.empty()) writeEncoders(d, folder / ("Encoders" + num + ".npz"));
  if (!d.imu.empty()) writeImu(d, folder / ("Imu" + num + ".npz"));
  if (!d.scans.empty()) writeHokuyo(d, folder / ("Hokuyo" + num + ".npz"));
  if (!d.rgbd.empty()) writeKinect(d, folder, num, images, progress, stop);
  if (d.groundTruth) writeGroundTruth(*d.groundTruth, folder, d.metadata);
}

}  // namespace pfslam::sim
