#include "sim/relations_sampler.h"

#include <charconv>
#include <cmath>
#include <cstdio>
#include <ostream>

#include "common/atomic_file.h"
#include "geometry/angle.h"

namespace pfslam::sim {
namespace {

struct Node {
  std::size_t scan;
  double driven;  // metres along the path at this node
};

std::vector<Node> pickNodes(const std::vector<TimedPose>& truth, const RelationSampling& s) {
  std::vector<Node> nodes;
  if (truth.empty()) return nodes;
  nodes.push_back({0, 0.0});
  double driven = 0.0, sinceDist = 0.0, sinceAngle = 0.0;
  for (std::size_t k = 1; k < truth.size(); ++k) {
    const Pose2 step = Pose2::between(truth[k - 1].pose, truth[k].pose);
    const double d = std::hypot(step.x, step.y);
    driven += d;
    sinceDist += d;
    sinceAngle += std::abs(wrapAngle(step.theta));
    if (sinceDist >= s.nodeDistance || sinceAngle >= s.nodeAngle) {
      nodes.push_back({k, driven});
      sinceDist = sinceAngle = 0.0;
    }
  }
  return nodes;
}

Relation relationOf(const std::vector<TimedPose>& truth, std::size_t a, std::size_t b) {
  return {truth[a].t, truth[b].t, Pose2::between(truth[a].pose, truth[b].pose)};
}

}  // namespace

SampledRelations sampleRelations(const std::vector<TimedPose>& truth, const RelationSampling& s) {
  SampledRelations out;
  const std::vector<Node> nodes = pickNodes(truth, s);
  for (std::size_t k = 1; k < nodes.size(); ++k) {
    out.relations.push_back(relationOf(truth, nodes[k - 1].scan, nodes[k].scan));
  }
  out.sequential = out.relations.size();
  for (std::size_t j = 0; j < nodes.size(); ++j) {
    const Pose2& pj = truth[nodes[j].scan].pose;
    std::size_t best = nodes.size();
    double bestDist = s.revisitDistance;
    for (std::size_t i = 0; i < j && nodes[j].driven - nodes[i].driven >= s.revisitGap; ++i) {
      const Pose2& pi = truth[nodes[i].scan].pose;
      const double dist = std::hypot(pj.x - pi.x, pj.y - pi.y);
      if (dist <= bestDist && std::abs(wrapAngle(pj.theta - pi.theta)) <= s.revisitAngle) {
        bestDist = dist;
        best = i;
      }
    }
    if (best < nodes.size()) {
      out.relations.push_back(relationOf(truth, nodes[best].scan, nodes[j].scan));
    }
  }
  out.revisits = out.relations.size() - out.sequential;
  return out;
}

void writeRelations(const std::filesystem::path& file, const std::vector<Relation>& relations) {
  writeFileAtomically(file, [&](std::ostream& out) {
    char t1[64], t2[64], line[256];
    for (const Relation& r : relations) {
      *std::to_chars(t1, t1 + sizeof t1 - 1, r.t1).ptr = '\0';
      *std::to_chars(t2, t2 + sizeof t2 - 1, r.t2).ptr = '\0';
      std::snprintf(line, sizeof line, "%s %s %.9f %.9f 0 0 0 %.9f\n", t1, t2, r.delta.x, r.delta.y,
                    r.delta.theta);
      out << line;
    }
  });
}

}  // namespace pfslam::sim
