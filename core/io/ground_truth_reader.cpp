#include "io/ground_truth_reader.h"

#include <fstream>

#include <nlohmann/json.hpp>
#include <opencv2/imgcodecs.hpp>

#include "common/error.h"
#include "io/quoted_path.h"
#include "io/tum_reader.h"

namespace pfslam {
namespace {

namespace fs = std::filesystem;

template <typename T>
T field(const nlohmann::json& j, const char* key, const fs::path& file) {
  if (!j.contains(key)) throw DataError(quotedPath(file) + ": missing key '" + key + "'");
  try {
    return j.at(key).get<T>();
  } catch (const nlohmann::json::exception&) {
    throw DataError(quotedPath(file) + ": key '" + key + "' has the wrong type");
  }
}

cv::Mat readRaster(const fs::path& file, int flags, int type) {
  cv::Mat m = cv::imread(file.string(), flags);
  if (m.empty()) throw DataError(quotedPath(file) + ": missing or not a readable PNG image");
  if (m.type() != type) throw DataError(quotedPath(file) + ": unexpected image type");
  return m;
}

}  // namespace

std::optional<GroundTruth> readSimGroundTruth(const fs::path& folder) {
  const fs::path file = folder / "groundtruth.json";
  std::error_code ec;
  if (!fs::exists(file, ec)) return std::nullopt;
  // A folder of that name opens as a stream whose first read throws
  // std::ios_base::failure (EISDIR; found by fuzz_ground_truth), so it is refused here.
  if (!fs::is_regular_file(file, ec)) throw DataError(quotedPath(file) + ": not a regular file");
  std::ifstream in(file);
  if (!in) throw DataError(quotedPath(file) + ": cannot be opened for reading");
  nlohmann::json j;
  try {
    in >> j;
  } catch (const nlohmann::json::exception& e) {
    throw DataError(quotedPath(file) + ": not valid JSON (" + e.what() + ")");
  } catch (const std::ios_base::failure& e) {
    throw DataError(quotedPath(file) + ": read error (" + e.what() + ")");
  }
  if (!j.is_object() || field<std::string>(j, "format", file) != "pfslam-sim-groundtruth" ||
      field<int>(j, "version", file) != 1) {
    throw DataError(quotedPath(file) + ": expected format 'pfslam-sim-groundtruth' version 1");
  }
  GroundTruth gt;
  gt.originX = field<double>(j, "origin_x", file);
  gt.originY = field<double>(j, "origin_y", file);
  gt.resolution = field<double>(j, "resolution", file);
  if (!(gt.resolution > 0.0)) throw DataError(quotedPath(file) + ": resolution must be > 0");
  gt.poses = readTumTrajectory(folder / field<std::string>(j, "trajectory", file));
  gt.occupancy =
      readRaster(folder / field<std::string>(j, "occupancy", file), cv::IMREAD_GRAYSCALE, CV_8UC1);
  gt.floorColour =
      readRaster(folder / field<std::string>(j, "floor_colour", file), cv::IMREAD_COLOR, CV_8UC3);
  if (gt.floorColour.size() != gt.occupancy.size()) {
    throw DataError(quotedPath(file) + ": the floor colour and occupancy rasters differ in size");
  }
  return gt;
}

}  // namespace pfslam
