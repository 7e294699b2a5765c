#pragma once
// Lazy image loading for RGB-D and stereo frames: the in-memory image when present,
// else cv::imread of the path, checked for the expected type.
#include <string>

#include <opencv2/core.hpp>

namespace pfslam {

// Returns `inMemory` when it is non-empty, else reads `path` with `imreadFlags`
// (cv::IMREAD_*). Throws DataError naming `role` and the path when the file cannot be
// read or its type is not `expectedType` (CV_8UC1, CV_8UC3, CV_16UC1…).
cv::Mat loadImage(const cv::Mat& inMemory, const std::string& path, int imreadFlags,
                  int expectedType, const std::string& role);

}  // namespace pfslam
