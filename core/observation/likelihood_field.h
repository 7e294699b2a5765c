#pragma once
// LikelihoodField: the likelihood-field observation model (Thrun, Burgard, Fox:
// Probabilistic Robotics, 2005, §6.4) over the distance field a TiledGrid keeps: a beam
// endpoint at distance d (metres) from the nearest occupied cell has log-likelihood
// −min(d, dmax)² / (2σ²), dmax being the field's truncation. Distances are interpolated
// bilinearly between cell centres, so the field is continuous and has a gradient for
// sub-cell scan refinement (scan_refiner.h).
//
// Frames: endpoints in the body frame (metres), poses body → world.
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

  // Distance (metres) at world point (x, y), bilinear between cell centres.
  double distance(double x, double y) const;
  // The same, with its gradient ∂d/∂(x, y) (metres per metre).
  double distance(double x, double y, Eigen::Vector2d& gradient) const;

  // Σ over every `stride`-th endpoint of −min(d, dmax)² / (2σ²) at `pose`; `matched`
  // (optional) counts endpoints closer than dmax to an occupied cell.
  double logLikelihood(const std::vector<Eigen::Vector2f>& body, const Pose2& pose, int stride,
                       int* matched = nullptr) const;

 private:
  // Distances (cells) of the four cell centres around (u, v) (cell units, centre-based).
  void corners(int c0, int r0, float out[4]) const;

  const TiledGrid& grid_;
  double sigma_;
  double inverseResolution_;
  double resolution_;
  double maxDistance_;
};

}  // namespace pfslam
