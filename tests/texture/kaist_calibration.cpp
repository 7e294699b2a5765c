#include "kaist_calibration.h"

#include <fstream>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

#include <opencv2/core/persistence.hpp>

namespace pfslam::test {
namespace {

std::vector<double> numbersAfter(const std::filesystem::path& file, const std::string& key) {
  std::ifstream in(file);
  if (!in) throw std::runtime_error("cannot open " + file.string());
  for (std::string line; std::getline(in, line);) {
    if (line.rfind(key, 0) != 0) continue;
    std::istringstream values(line.substr(key.size()));
    std::vector<double> out;
    for (double v; values >> v;) out.push_back(v);
    return out;
  }
  throw std::runtime_error(file.string() + ": no line starting with '" + key + "'");
}

void readCamera(const std::filesystem::path& yaml, cv::Mat& k, cv::Mat& d, cv::Mat& r, cv::Mat& p,
                int& width, int& height) {
  cv::FileStorage fs(yaml.string(), cv::FileStorage::READ);
  if (!fs.isOpened()) throw std::runtime_error("cannot open " + yaml.string());
  fs["camera_matrix"] >> k;
  fs["distortion_coefficients"] >> d;
  fs["rectification_matrix"] >> r;
  fs["projection_matrix"] >> p;
  fs["image_width"] >> width;
  fs["image_height"] >> height;
}

}  // namespace

KaistStereoCalibration readKaistStereoCalibration(const std::filesystem::path& dir) {
  KaistStereoCalibration out;
  StereoCalibration& s = out.stereo;
  readCamera(dir / "left_camera.yaml", s.leftK, s.leftD, s.leftR, s.leftP, s.width, s.height);
  int w = 0, h = 0;
  readCamera(dir / "right_camera.yaml", s.rightK, s.rightD, s.rightR, s.rightP, w, h);
  const std::vector<double> baseline =
      numbersAfter(dir / "stereo_param.txt", "Baseline of stereo cameras:");
  if (baseline.empty()) throw std::runtime_error("stereo_param.txt: no baseline value");
  s.baseline = baseline[0] / 1000.0;  // millimetres → metres
  const std::vector<double> r = numbersAfter(dir / "Vehicle2Stereo.txt", "R:");
  const std::vector<double> t = numbersAfter(dir / "Vehicle2Stereo.txt", "T:");
  if (r.size() != 9 || t.size() != 3) throw std::runtime_error("Vehicle2Stereo.txt: bad R or T");
  Eigen::Matrix3d rot;
  rot << r[0], r[1], r[2], r[3], r[4], r[5], r[6], r[7], r[8];
  out.leftToBody.linear() = rot;
  out.leftToBody.translation() = Eigen::Vector3d(t[0], t[1], t[2]);
  return out;
}

}  // namespace pfslam::test
