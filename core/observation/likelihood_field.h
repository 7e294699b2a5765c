#pragma once
// LikelihoodField: the likelihood-field observation model (Thrun, Burgard, Fox:
// Probabilistic Robotics, 2005, §6.4) over the distance field a TiledGrid keeps: a beam
// endpoint at distance d (metres) from the nearest occupied cell has log-likelihood
// −min(d, dmax)² / (2σ²), dmax being the field's truncation. Distances are interpolated
// bilinearly between cell centres, so the field is continuous and has a gradient for
// sub-cell scan refinement (scan_refiner.h).
//
// Frames: endpoints in the body frame (metres), poses body → world.
#include <array>
#include <cmath>
#include <cstdint>
#include <vector>

#include <Eigen/Core>

#include "geometry/pose2.h"
#include "mapping/tiled_grid.h"

namespace pfslam {

class LikelihoodField {
 public:
  // `sigma`: standard deviation of the beam endpoint (metres).
  LikelihoodField(const TiledGrid& grid, double sigma);

  const TiledGrid& grid() const { return grid_; }
  double sigma() const { return sigma_; }
  double maxDistance() const { return maxDistance_; }  // metres

  // ⌊u⌋ for |u| < 2³¹ (cells): truncation, one down below zero (the value std::floor
  // gives, without SSE4.1's roundsd).
  static int floorToInt(double u) {
    const int t = static_cast<int>(u);
    return t - static_cast<int>(u < t);
  }

  // Distance (metres) at world point (x, y), bilinear between cell centres (the value
  // of the gradient overload below, by the same arithmetic; inline for logLikelihood()).
  double distance(double x, double y) const {
    const Cell c = cellAt(x, y);
    const double bottom = c.d[0] + c.a * (c.d[1] - c.d[0]);
    const double top = c.d[2] + c.a * (c.d[3] - c.d[2]);
    return (bottom + c.b * (top - bottom)) * resolution_;
  }
  // The same, with its gradient ∂d/∂(x, y) (metres per metre; inline for the
  // Gauss–Newton loops of scan_refiner.cpp).
  double distance(double x, double y, Eigen::Vector2d& gradient) const {
    const Cell cell = cellAt(x, y);
    const double a = cell.a, b = cell.b;
    const float* d = cell.d;
    const double bottom = d[0] + a * (d[1] - d[0]);
    const double top = d[2] + a * (d[3] - d[2]);
    // d is in cells and (u, v) in cells: the gradient is metres per metre as it is.
    gradient.x() = (1.0 - b) * (d[1] - d[0]) + b * (d[3] - d[2]);
    gradient.y() = top - bottom;
    return (bottom + b * (top - bottom)) * resolution_;
  }

  // Σ over every `stride`-th endpoint of −min(d, dmax)² / (2σ²) at `pose`; `matched`
  // (optional) counts endpoints closer than dmax to an occupied cell.
  double logLikelihood(const std::vector<Eigen::Vector2f>& body, const Pose2& pose, int stride,
                       int* matched = nullptr) const;

  // logLikelihood() at every pose of the (2k+1)³ lattice centre + (i·stepXY, j·stepXY,
  // l·stepTheta), i, j, l ∈ [−k, k] (metres, metres, radians; world axes), into
  // out[((i+k)·n + j+k)·n + l+k], n = 2k+1: the same values by the same arithmetic, each
  // pose's sum in endpoint order, computed endpoint by endpoint so that the poses of one
  // heading share the endpoint's rotation and its cells' corner look-ups
  // (lattice_likelihood.cpp).
  void latticeLogLikelihoods(const std::vector<Eigen::Vector2f>& body, const Pose2& centre, int k,
                             double stepXY, double stepTheta, int stride,
                             std::vector<double>& out) const;

 private:
  // The interpolation cell of (x, y): fractions a, b (cells) from the lower-left cell
  // centre and the distances (cells) at its four corners. Cell centres sit at
  // (c + ½)·res.
  struct Cell {
    double a = 0.0, b = 0.0;
    float d[4];
  };
  Cell cellAt(double x, double y) const {
    const double u = x * inverseResolution_ - 0.5, v = y * inverseResolution_ - 0.5;
    const int fc = floorToInt(u), fr = floorToInt(v);
    Cell c;
    c.a = u - fc;
    c.b = v - fr;
    corners(fc, fr, c.d);
    return c;
  }
  // Stored distance code → cells (code / kDistanceScale, exact), by table.
  static float codeCells(std::uint8_t code) {
    static constexpr auto kTable = [] {
      std::array<float, 256> t{};
      for (int i = 0; i < 256; ++i)
        t[i] = static_cast<float>(i) * (1.0F / TiledGrid::kDistanceScale);
      return t;
    }();
    return kTable[code];
  }
  // Distances (cells) of the four cell centres around (u, v) (cell units, centre-based).
  void corners(int c0, int r0, float out[4]) const {
    constexpr int kLast = TiledGrid::kTileSide - 1;
    if ((c0 & kLast) != kLast && (r0 & kLast) != kLast) {
      // All four in one tile (the common case): one table look-up.
      const auto* tile = grid_.tileOfCell(c0, r0);
      if (!tile) {
        out[0] = out[1] = out[2] = out[3] = grid_.maxDistanceCells();
        return;
      }
      const int i = TiledGrid::localIndex(c0, r0);
      out[0] = codeCells(tile->distance[i]);
      out[1] = codeCells(tile->distance[i + 1]);
      out[2] = codeCells(tile->distance[i + TiledGrid::kTileSide]);
      out[3] = codeCells(tile->distance[i + TiledGrid::kTileSide + 1]);
      return;
    }
    out[0] = grid_.distanceCells(c0, r0);
    out[1] = grid_.distanceCells(c0 + 1, r0);
    out[2] = grid_.distanceCells(c0, r0 + 1);
    out[3] = grid_.distanceCells(c0 + 1, r0 + 1);
  }

  const TiledGrid& grid_;
  double sigma_;
  double inverseResolution_;
  double resolution_;
  double maxDistance_;
};

}  // namespace pfslam
