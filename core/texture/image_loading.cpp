#include "texture/image_loading.h"

#include <filesystem>

#include <opencv2/imgcodecs.hpp>

#include "common/error.h"

namespace pfslam {
namespace {

std::string typeName(int type) {
  switch (type) {
    case CV_8UC1:
      return "8-bit, 1 channel";
    case CV_8UC3:
      return "8-bit, 3 channels";
    case CV_16UC1:
      return "16-bit, 1 channel";
    default:
      return "OpenCV type " + std::to_string(type);
  }
}

}  // namespace

cv::Mat loadImage(const cv::Mat& inMemory, const std::string& path, int imreadFlags,
                  int expectedType, const std::string& role) {
  cv::Mat image = inMemory;
  std::string where = role + " (in memory)";
  if (image.empty()) {
    where = role + " " + path;
    if (path.empty()) throw DataError(role + ": no image in memory and no path");
    if (!std::filesystem::is_regular_file(path)) throw DataError(where + ": file not found");
    try {
      image = cv::imread(path, imreadFlags);
    } catch (const cv::Exception& e) {
      throw DataError(where + ": cannot decode image (" + e.what() + ")");
    }
    if (image.empty()) throw DataError(where + ": cannot decode image");
  }
  if (image.type() != expectedType) {
    throw DataError(where + ": expected " + typeName(expectedType) + ", got " +
                    typeName(image.type()));
  }
  return image;
}

}  // namespace pfslam
