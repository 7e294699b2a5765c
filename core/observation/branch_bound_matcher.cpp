#include "observation/branch_bound_matcher.h"

#include <algorithm>
#include <cmath>
#include <cstddef>

#include "geometry/angle.h"

namespace pfslam {
namespace {

struct Node {
  int yaw = 0;         // index into lattice.yaws
  int dx = 0, dy = 0;  // first translation of the block, cells
  int height = 0;      // block side 2^height
  float bound = 0.0F;
};

float sumAt(const ScoreRaster& r, const std::vector<Eigen::Vector2i>& cells, int dx, int dy) {
  float sum = 0.0F;
  for (const Eigen::Vector2i& c : cells) sum += r.at(c.x() + dx, c.y() + dy);
  return sum;
}

// Translations within `radius` cells (Chebyshev) of (dx, dy), every yaw: the poses a
// runner-up search leaves out (radius < 0: none).
struct Exclusion {
  int dx = 0, dy = 0, radius = -1;
  // Whether every translation of the 2^h block at (x, y) is excluded.
  bool covers(int x, int y, int side) const {
    return radius >= 0 && x >= dx - radius && x + side - 1 <= dx + radius && y >= dy - radius &&
           y + side - 1 <= dy + radius;
  }
};

class Search {
 public:
  Search(const MaxPyramid& p, const WideMatchLattice& l, Exclusion e = {})
      : pyramid_(p), lattice_(l), exclusion_(e) {
    indexCells();
  }

  void run(std::vector<Node> roots) {
    std::sort(roots.begin(), roots.end(),
              [](const Node& a, const Node& b) { return a.bound > b.bound; });
    for (const Node& n : roots) expand(n);
  }
  bool found() const { return found_; }
  const Node& best() const { return best_; }
  long scored() const { return scored_; }

  // Σ of level h under yaw's cells shifted by (dx, dy), |dx|, |dy| ≤ window; counted.
  float score(int yaw, int dx, int dy, int h) {
    ++scored_;
    const ScoreRaster& r = pyramid_.level(h);
    if (offsets_.empty()) return sumAt(r, lattice_.cells[static_cast<std::size_t>(yaw)], dx, dy);
    // Every shifted cell lies in the raster: the same sum, in the same order, without
    // the bounds checks of ScoreRaster::at.
    const float* base = r.values.data() + static_cast<std::ptrdiff_t>(dy) * r.width + dx;
    float sum = 0.0F;
    for (const std::ptrdiff_t i : offsets_[static_cast<std::size_t>(yaw)]) sum += base[i];
    return sum;
  }

 private:
  // offsets_[yaw][k]: index in the rasters of cell k of that yaw, when the window's shifts
  // of every cell fall inside the rasters (all levels share level 0's extent); else empty.
  void indexCells() {
    const ScoreRaster& r = pyramid_.level(0);
    const int w = lattice_.window;
    if (lattice_.cells.empty() || lattice_.minCell.x() - w < r.cx0 ||
        lattice_.minCell.y() - w < r.cy0 || lattice_.maxCell.x() + w >= r.cx0 + r.width ||
        lattice_.maxCell.y() + w >= r.cy0 + r.height)
      return;
    offsets_.resize(lattice_.cells.size());
    for (std::size_t j = 0; j < lattice_.cells.size(); ++j) {
      offsets_[j].reserve(lattice_.cells[j].size());
      for (const Eigen::Vector2i& c : lattice_.cells[j])
        offsets_[j].push_back(static_cast<std::ptrdiff_t>(c.y() - r.cy0) * r.width +
                              (c.x() - r.cx0));
    }
  }

  // score() of n's four child blocks (dx + ox·s, dy + oy·s), s = 2^(height−1), into
  // out[2·oy + ox] (those of ox = 1 only when `right`, of oy = 1 only when `up`; not
  // counted in scored()). The four sums run in one pass over the cells, each in score()'s
  // order (the same floats): four independent chains of additions instead of one.
  void scoreChildren(const Node& n, bool right, bool up, float out[4]) const {
    const int h = n.height - 1, s = 1 << h;
    const ScoreRaster& r = pyramid_.level(h);
    if (offsets_.empty()) {
      const auto& cells = lattice_.cells[static_cast<std::size_t>(n.yaw)];
      for (int k = 0; k < 4; ++k) {
        if (((k & 1) && !right) || ((k & 2) && !up)) continue;
        out[k] = sumAt(r, cells, n.dx + (k & 1) * s, n.dy + (k >> 1) * s);
      }
      return;
    }
    // A child left out reads its sibling's cells instead (inside the raster).
    const std::ptrdiff_t sx = right ? s : 0, sy = up ? static_cast<std::ptrdiff_t>(s) * r.width : 0;
    const float* b0 = r.values.data() + static_cast<std::ptrdiff_t>(n.dy) * r.width + n.dx;
    const float *b1 = b0 + sx, *b2 = b0 + sy, *b3 = b0 + sx + sy;
    float s0 = 0.0F, s1 = 0.0F, s2 = 0.0F, s3 = 0.0F;
    for (const std::ptrdiff_t i : offsets_[static_cast<std::size_t>(n.yaw)]) {
      s0 += b0[i];
      s1 += b1[i];
      s2 += b2[i];
      s3 += b3[i];
    }
    out[0] = s0;
    out[1] = s1;
    out[2] = s2;
    out[3] = s3;
  }

  void expand(const Node& n) {
    if (found_ && n.bound <= best_.bound) return;
    if (exclusion_.covers(n.dx, n.dy, 1 << n.height)) return;
    if (n.height == 0) {
      best_ = n;
      found_ = true;
      return;
    }
    const int h = n.height - 1, s = 1 << h, w = lattice_.window;
    // A child block that starts outside the window is not made.
    const bool right = n.dx + s <= w, up = n.dy + s <= w;
    float bounds[4];
    scoreChildren(n, right, up, bounds);
    Node children[4];
    int count = 0;
    for (int oy = 0; oy < 2; ++oy) {
      for (int ox = 0; ox < 2; ++ox) {
        if ((ox && !right) || (oy && !up)) continue;
        children[count++] = {n.yaw, n.dx + ox * s, n.dy + oy * s, h, bounds[2 * oy + ox]};
      }
    }
    scored_ += count;
    // Highest bound first, ties in generation order (the order std::sort's insertion
    // sort gives a range this short).
    for (int i = 1; i < count; ++i) {
      const Node key = children[i];
      int j = i;
      for (; j > 0 && key.bound > children[j - 1].bound; --j) children[j] = children[j - 1];
      children[j] = key;
    }
    for (int i = 0; i < count; ++i) expand(children[i]);
  }

  const MaxPyramid& pyramid_;
  const WideMatchLattice& lattice_;
  Exclusion exclusion_;
  std::vector<std::vector<std::ptrdiff_t>> offsets_;
  Node best_;
  bool found_ = false;
  long scored_ = 0;
};

WideMatchResult resultOf(const WideMatchLattice& l, const Pose2& guess, int yaw, int dx, int dy,
                         double score) {
  WideMatchResult r;
  r.pose = {guess.x + dx * l.resolution, guess.y + dy * l.resolution,
            wrapAngle(l.yaws[static_cast<std::size_t>(yaw)])};
  r.score = score;
  const std::size_t n = l.cells.empty() ? 0 : l.cells.front().size();
  r.meanScore = n > 0 ? score / static_cast<double>(n) : 0.0;
  return r;
}

}  // namespace

WideMatchLattice wideMatchLattice(const std::vector<Eigen::Vector2f>& body, const Pose2& guess,
                                  double resolution, const WideMatchOptions& o) {
  WideMatchLattice l;
  l.resolution = resolution;
  l.window = static_cast<int>(std::ceil(o.linearWindow / resolution - 1e-9));
  const std::size_t stride = static_cast<std::size_t>(std::max(1, o.beamStride));
  double range = resolution;
  for (std::size_t i = 0; i < body.size(); i += stride)
    range = std::max(range, static_cast<double>(body[i].norm()));
  double step = o.angularStep;
  if (step <= 0.0) step = std::acos(1.0 - resolution * resolution / (2.0 * range * range));
  const int half = static_cast<int>(std::ceil(o.angularWindow / step - 1e-9));
  const double inverse = 1.0 / resolution;
  l.minCell = Eigen::Vector2i::Constant(1 << 30);
  l.maxCell = Eigen::Vector2i::Constant(-(1 << 30));
  for (int j = -half; j <= half; ++j) {
    const double theta = guess.theta + j * step;
    const double c = std::cos(theta), s = std::sin(theta);
    l.yaws.push_back(theta);
    auto& cells = l.cells.emplace_back();
    for (std::size_t i = 0; i < body.size(); i += stride) {
      const auto& p = body[i];
      const Eigen::Vector2i cell(
          static_cast<int>(std::floor((guess.x + c * p.x() - s * p.y()) * inverse)),
          static_cast<int>(std::floor((guess.y + s * p.x() + c * p.y()) * inverse)));
      cells.push_back(cell);
      l.minCell = l.minCell.cwiseMin(cell);
      l.maxCell = l.maxCell.cwiseMax(cell);
    }
  }
  if (body.empty()) l.minCell = l.maxCell = Eigen::Vector2i::Zero();
  return l;
}

int wideMatchLevels(const WideMatchLattice& l) {
  int h = 0;
  while ((1 << h) < 2 * l.window + 1) ++h;
  return h + 1;
}

void wideMatchRegion(const WideMatchLattice& l, int& cx0, int& cy0, int& width, int& height) {
  cx0 = l.minCell.x() - l.window;
  cy0 = l.minCell.y() - l.window;
  width = l.maxCell.x() - l.minCell.x() + 2 * l.window + 1;
  height = l.maxCell.y() - l.minCell.y() + 2 * l.window + 1;
}

namespace {

WideMatchResult searchLattice(const MaxPyramid& pyramid, const WideMatchLattice& l,
                              const Pose2& guess, Exclusion exclusion) {
  const int top = std::min(pyramid.levels(), wideMatchLevels(l)) - 1;
  const int side = 1 << top, w = l.window;
  Search search(pyramid, l, exclusion);
  std::vector<Node> roots;
  for (int j = 0; j < static_cast<int>(l.yaws.size()); ++j) {
    for (int dy = -w; dy <= w; dy += side) {
      for (int dx = -w; dx <= w; dx += side)
        roots.push_back({j, dx, dy, top, search.score(j, dx, dy, top)});
    }
  }
  search.run(std::move(roots));
  if (!search.found()) return resultOf(l, guess, static_cast<int>(l.yaws.size()) / 2, 0, 0, 0.0);
  const Node& b = search.best();
  WideMatchResult r = resultOf(l, guess, b.yaw, b.dx, b.dy, b.bound);
  r.nodesScored = search.scored();
  return r;
}

}  // namespace

WideMatchResult branchAndBoundMatch(const MaxPyramid& pyramid, const WideMatchLattice& l,
                                    const Pose2& guess) {
  return searchLattice(pyramid, l, guess, Exclusion{});
}

WideMatchResult runnerUpMatch(const MaxPyramid& pyramid, const WideMatchLattice& l,
                              const Pose2& guess, const Pose2& best, double distance) {
  const double inverse = 1.0 / l.resolution;
  Exclusion e;
  e.dx = static_cast<int>(std::lround((best.x - guess.x) * inverse));
  e.dy = static_cast<int>(std::lround((best.y - guess.y) * inverse));
  e.radius = static_cast<int>(std::floor(distance * inverse + 1e-9));
  return searchLattice(pyramid, l, guess, e);
}

WideMatchResult bruteForceMatch(const ScoreRaster& raster, const WideMatchLattice& l,
                                const Pose2& guess) {
  const int w = l.window;
  int by = static_cast<int>(l.yaws.size()) / 2, bx = 0, bdy = 0;
  float best = -1.0F;
  long scored = 0;
  for (int j = 0; j < static_cast<int>(l.yaws.size()); ++j) {
    for (int dy = -w; dy <= w; ++dy) {
      for (int dx = -w; dx <= w; ++dx) {
        const float s = sumAt(raster, l.cells[static_cast<std::size_t>(j)], dx, dy);
        ++scored;
        if (s > best) {
          best = s;
          by = j;
          bx = dx;
          bdy = dy;
        }
      }
    }
  }
  WideMatchResult r = resultOf(l, guess, by, bx, bdy, std::max(0.0F, best));
  r.nodesScored = scored;
  return r;
}

WideMatchResult wideMatch(const TiledGrid& grid, double sigma,
                          const std::vector<Eigen::Vector2f>& body, const Pose2& guess,
                          const WideMatchOptions& options) {
  const WideMatchLattice lattice = wideMatchLattice(body, guess, grid.resolution(), options);
  int cx0 = 0, cy0 = 0, width = 0, height = 0;
  wideMatchRegion(lattice, cx0, cy0, width, height);
  const MaxPyramid pyramid(likelihoodScores(grid, sigma, cx0, cy0, width, height),
                           wideMatchLevels(lattice));
  return branchAndBoundMatch(pyramid, lattice, guess);
}

namespace {

// The best mean score of `old` on `r` over the lattice around the local match `local`
// (±OldMapMatch::kLocalCells cells, ±kLocalYawSteps of the wide lattice's yaw step): a
// lattice maximum like the wide candidate, so that the comparison is between maxima (a
// single pose's score against the maximum over the wide window would favour the wide
// window by the cell quantisation alone).
double localBest(const ScoreRaster& r, const std::vector<Eigen::Vector2f>& old, const Pose2& local,
                 double resolution, const WideMatchLattice& wide) {
  WideMatchOptions near;
  near.linearWindow = OldMapMatch::kLocalCells * resolution;
  near.angularStep = wide.yaws.size() > 1 ? std::abs(wide.yaws[1] - wide.yaws[0]) : 0.0;
  near.angularWindow = OldMapMatch::kLocalYawSteps * near.angularStep;
  if (near.angularStep <= 0.0) near.angularWindow = near.angularStep = 1.0;  // one yaw
  return bruteForceMatch(r, wideMatchLattice(old, local, resolution, near), local).meanScore;
}

// oldMapMatch() given its endpoints on old map and `scores`(cx0, cy0, width, height), the
// map's old-map score raster over a region.
template <class Scores>
OldMapMatch matchOnOldMap(std::vector<Eigen::Vector2f> old, double resolution, const Pose2& guess,
                          const Pose2& local, WideMatchOptions options, Scores&& scores) {
  OldMapMatch m;
  m.endpoints = std::move(old);
  if (m.endpoints.size() < OldMapMatch::kMinEndpoints) return m;
  options.beamStride = 1;  // the endpoints are strided already
  const WideMatchLattice lattice = wideMatchLattice(m.endpoints, guess, resolution, options);
  int cx0 = 0, cy0 = 0, width = 0, height = 0;
  wideMatchRegion(lattice, cx0, cy0, width, height);
  const MaxPyramid pyramid(scores(cx0, cy0, width, height), wideMatchLevels(lattice));
  m.candidate = branchAndBoundMatch(pyramid, lattice, guess);
  m.runnerUpMeanScore =
      runnerUpMatch(pyramid, lattice, guess, m.candidate.pose, OldMapMatch::kDistinctDistance)
          .meanScore;
  m.localMeanScore = localBest(pyramid.level(0), m.endpoints, local, resolution, lattice);
  return m;
}

}  // namespace

OldMapMatch oldMapMatch(const TiledGrid& grid, double sigma,
                        const std::vector<Eigen::Vector2f>& body, const Pose2& guess,
                        const Pose2& local, const WideMatchOptions& options, double before) {
  const CellStamp stampOf = [&](int cx, int cy) { return grid.stampOfCell(cx, cy); };
  return matchOnOldMap(
      endpointsOnOldMap(stampOf, grid.resolution(), body, local, options.beamStride, before),
      grid.resolution(), guess, local, options, [&](int cx0, int cy0, int w, int h) {
        return oldMapScores(grid, sigma, before, cx0, cy0, w, h);
      });
}

OldMapMatch oldMapMatch(const OccupancyGrid& grid, const RevisitStamps& stamps,
                        const std::vector<Eigen::Vector2f>& body, const Pose2& guess,
                        const Pose2& local, const WideMatchOptions& options, double before) {
  const double res = grid.resolution();
  const CellStamp stampOf = [&](int cx, int cy) {
    return stamps.stampAt((cx + 0.5) * res, (cy + 0.5) * res);
  };
  return matchOnOldMap(endpointsOnOldMap(stampOf, res, body, local, options.beamStride, before),
                       res, guess, local, options, [&](int cx0, int cy0, int w, int h) {
                         ScoreRaster r = occupancyScores(grid, cx0, cy0, w, h);
                         keepOldMap(r, stampOf, before);
                         return r;
                       });
}

WideMatchResult wideMatch(const OccupancyGrid& grid, const std::vector<Eigen::Vector2f>& body,
                          const Pose2& guess, const WideMatchOptions& options) {
  const WideMatchLattice lattice = wideMatchLattice(body, guess, grid.resolution(), options);
  int cx0 = 0, cy0 = 0, width = 0, height = 0;
  wideMatchRegion(lattice, cx0, cy0, width, height);
  const MaxPyramid pyramid(occupancyScores(grid, cx0, cy0, width, height),
                           wideMatchLevels(lattice));
  return branchAndBoundMatch(pyramid, lattice, guess);
}

}  // namespace pfslam
