#include "eval/relations.h"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <optional>
#include <sstream>

#include "common/error.h"
#include "geometry/angle.h"

namespace pfslam {
namespace {

// Index of the pose nearest to t within tolerance.
std::optional<std::size_t> nearestPose(const std::vector<TimedPose>& trajectory, double t,
                                       double tolerance) {
  const auto it = std::lower_bound(trajectory.begin(), trajectory.end(), t,
                                   [](const TimedPose& p, double time) { return p.t < time; });
  std::optional<std::size_t> best;
  double bestGap = tolerance;
  for (auto candidate : {it, it == trajectory.begin() ? it : std::prev(it)}) {
    if (candidate == trajectory.end()) continue;
    const double gap = std::abs(candidate->t - t);
    if (gap <= bestGap) {
      bestGap = gap;
      best = static_cast<std::size_t>(candidate - trajectory.begin());
    }
  }
  return best;
}

}  // namespace

std::vector<Relation> readRelations(const std::filesystem::path& file) {
  std::ifstream in(file);
  if (!in) throw DataError(file.string() + ": cannot open the relations file");
  std::vector<Relation> out;
  std::string line;
  for (std::size_t number = 1; std::getline(in, line); ++number) {
    const auto first = line.find_first_not_of(" \t\r");
    if (first == std::string::npos || line[first] == '#') continue;
    std::istringstream fields(line);
    Relation r;
    double dz = 0, roll = 0, pitch = 0;
    if (!(fields >> r.t1 >> r.t2 >> r.delta.x >> r.delta.y >> dz >> roll >> pitch >>
          r.delta.theta) ||
        !std::isfinite(r.t1) || !std::isfinite(r.t2) || !std::isfinite(r.delta.x) ||
        !std::isfinite(r.delta.y) || !std::isfinite(r.delta.theta)) {
      throw DataError(file.string() + ":" + std::to_string(number) +
                      ": expected 8 numbers \"t1 t2 dx dy dz droll dpitch dyaw\"");
    }
    out.push_back(r);
  }
  return out;
}

MeanStd meanStd(const std::vector<double>& v) {
  MeanStd m;
  if (v.empty()) return m;
  for (double x : v) m.mean += x;
  m.mean /= static_cast<double>(v.size());
  double var = 0.0;
  for (double x : v) var += (x - m.mean) * (x - m.mean);
  m.std = std::sqrt(var / static_cast<double>(v.size()));
  return m;
}

RelationsError evaluateRelations(const std::vector<TimedPose>& trajectory,
                                 const std::vector<Relation>& relations, double tolerance) {
  RelationsError result;
  std::vector<double> trans, rot, trans2, rot2;
  for (const Relation& r : relations) {
    const auto i = nearestPose(trajectory, r.t1, tolerance);
    const auto j = nearestPose(trajectory, r.t2, tolerance);
    if (!i || !j) {
      ++result.unmatched;
      continue;
    }
    const Pose2 estimated = Pose2::between(trajectory[*i].pose, trajectory[*j].pose);
    const Pose2 error = estimated * r.delta.inverse();
    const double t = std::hypot(error.x, error.y);
    const double a = std::abs(radToDeg(wrapAngle(error.theta)));
    trans.push_back(t);
    rot.push_back(a);
    trans2.push_back(t * t);
    rot2.push_back(a * a);
  }
  result.scored = trans.size();
  result.translation = meanStd(trans);
  result.rotation = meanStd(rot);
  result.translationSquared = meanStd(trans2);
  result.rotationSquared = meanStd(rot2);
  return result;
}

}  // namespace pfslam
