#include "io/kaist_param.h"

#include <cmath>

#include "common/error.h"
#include "io/text_tokens.h"

namespace pfslam {
namespace {

std::string_view trim(std::string_view s) {
  while (!s.empty() && TokenCursor::isSpace(s.front())) s.remove_prefix(1);
  while (!s.empty() && TokenCursor::isSpace(s.back())) s.remove_suffix(1);
  return s;
}

double positive(const KaistParams& p, const std::string& key, const std::string& where) {
  const double v = kaistValues(p, key, 1, where)[0];
  if (!(v > 0.0) || !std::isfinite(v)) {
    throw DataError(where + ": '" + key + "' must be a positive number");
  }
  return v;
}

}  // namespace

KaistParams parseKaistParams(std::string_view text, const std::string& where) {
  KaistParams out;
  forEachLine(text, [&](std::string_view line, std::size_t lineNo) {
    const std::size_t colon = line.find(':');
    if (colon == std::string_view::npos || trim(line).starts_with("*")) return;
    const std::string key(trim(line.substr(0, colon)));
    std::vector<double> values;
    TokenCursor tokens(line.substr(colon + 1));
    for (std::string_view tok = tokens.next(); !tok.empty(); tok = tokens.next()) {
      if (tok.front() == '(') break;  // unit, e.g. "(degree)"
      double v = 0.0;
      if (!parseDouble(tok, v) || !std::isfinite(v)) {
        throw DataError(where + ":" + std::to_string(lineNo) + ": '" + key +
                        "': expected finite numbers, got '" + std::string(tok.substr(0, 40)) + "'");
      }
      values.push_back(v);
    }
    out[key] = std::move(values);
  });
  return out;
}

std::vector<double> kaistValues(const KaistParams& p, const std::string& key, std::size_t count,
                                const std::string& where) {
  const auto it = p.find(key);
  if (it == p.end()) throw DataError(where + ": missing '" + key + ":' line");
  if (it->second.size() != count) {
    throw DataError(where + ": '" + key + "' expected " + std::to_string(count) + " numbers, got " +
                    std::to_string(it->second.size()));
  }
  return it->second;
}

KaistExtrinsic parseKaistExtrinsic(std::string_view text, const std::string& where) {
  const KaistParams p = parseKaistParams(text, where);
  const std::vector<double> rpy = kaistValues(p, "RPY", 3, where);
  const std::vector<double> r = kaistValues(p, "R", 9, where);
  const std::vector<double> t = kaistValues(p, "T", 3, where);
  Eigen::Matrix3d R;
  R << r[0], r[1], r[2], r[3], r[4], r[5], r[6], r[7], r[8];
  const double orthoError = (R.transpose() * R - Eigen::Matrix3d::Identity()).cwiseAbs().maxCoeff();
  if (orthoError > 1e-3 || R.determinant() < 0.0) {
    throw DataError(where + ": 'R' is not a rotation matrix (expected orthonormal, det +1)");
  }
  KaistExtrinsic e;
  e.rpyDeg = {rpy[0], rpy[1], rpy[2]};
  e.sensorToVehicle.linear() = R;
  e.sensorToVehicle.translation() = Eigen::Vector3d(t[0], t[1], t[2]);
  return e;
}

KaistEncoderParams parseKaistEncoder(std::string_view text, const std::string& where) {
  const KaistParams p = parseKaistParams(text, where);
  KaistEncoderParams e;
  e.resolution = positive(p, "Encoder resolution", where);
  e.leftDiameter = positive(p, "Encoder left wheel diameter", where);
  e.rightDiameter = positive(p, "Encoder right wheel diameter", where);
  e.wheelBase = positive(p, "Encoder wheel base", where);
  return e;
}

std::size_t KaistLidarParams::beams() const {
  return static_cast<std::size_t>(std::lround(fovDeg / resolutionDeg)) + 1;
}

KaistLidarParams parseKaistLidar(std::string_view text, const std::string& where) {
  const KaistParams p = parseKaistParams(text, where);
  KaistLidarParams l;
  l.fovDeg = positive(p, "FOV", where);
  l.startDeg = kaistValues(p, "Start angle", 1, where)[0];
  l.endDeg = kaistValues(p, "End angle", 1, where)[0];
  l.resolutionDeg = positive(p, "Angular resolution", where);
  l.maxRange = positive(p, "Max range", where);
  if (std::abs(l.endDeg - l.startDeg - l.fovDeg) > 1e-6 || l.fovDeg > 360.0 ||
      l.fovDeg / l.resolutionDeg > 1e5) {
    throw DataError(where +
                    ": expected End angle − Start angle = FOV ≤ 360° and a resolution "
                    "giving at most 100000 beams");
  }
  return l;
}

double parseKaistBaseline(std::string_view text, const std::string& where) {
  const KaistParams p = parseKaistParams(text, where);
  return positive(p, "Baseline of stereo cameras", where) / 1000.0;  // mm → m
}

}  // namespace pfslam
