// LikelihoodField::latticeLogLikelihoods: the likelihood field's log-likelihood
// (Thrun, Burgard, Fox: Probabilistic Robotics §6.4) on the pose lattice of the improved
// proposal (Grisetti et al., IEEE T-RO 2007, §IV). The values are logLikelihood()'s at
// each pose, bit for bit: the same expressions in the same order, each pose's sum
// accumulated over the endpoints in their order. What is shared is only what the poses of
// one heading compute alike: the endpoint's rotation (c·p, s·p), its world coordinate and
// interpolation cell along x for each i (and along y for each j), and the corner distances
// of each distinct interpolation cell (the lattice spans a fraction of a cell, so 1–4 of
// them per endpoint instead of (2k+1)² look-ups).
#include <cmath>

#include "observation/likelihood_field.h"

namespace pfslam {
namespace {

// One axis of an endpoint at one lattice offset: the interpolation cell's lower index and
// the fraction (cells) from its centre, as LikelihoodField::cellAt() computes them.
struct AxisCell {
  int index = 0;
  double fraction = 0.0;
};

AxisCell axisCell(double world, double inverseResolution) {
  const double u = world * inverseResolution - 0.5;
  const int f = LikelihoodField::floorToInt(u);
  return {f, u - f};
}

}  // namespace

void LikelihoodField::latticeLogLikelihoods(const std::vector<Eigen::Vector2f>& body,
                                            const Pose2& centre, int k, double stepXY,
                                            double stepTheta, int stride,
                                            std::vector<double>& out) const {
  const int n = 2 * k + 1;
  out.assign(static_cast<std::size_t>(n) * n * n, 0.0);
  const double scale = -0.5 / (sigma_ * sigma_);
  std::vector<double> xs(n), ys(n);  // lattice x, y (metres, world)
  for (int i = -k; i <= k; ++i) {
    xs[i + k] = centre.x + i * stepXY;
    ys[i + k] = centre.y + i * stepXY;
  }
  std::vector<AxisCell> cu(n), cv(n);
  // Corner distances of the current column's distinct cells (q), and which of them each j
  // reads (qj: a pointer, not a copy; a 16-byte reload of four just stored floats stalls).
  std::vector<float> q(static_cast<std::size_t>(n) * 4);
  std::vector<const float*> qj(n);
  for (int l = -k; l <= k; ++l) {
    const double theta = centre.theta + l * stepTheta;
    const double c = std::cos(theta), s = std::sin(theta);
    for (std::size_t e = 0; e < body.size(); e += static_cast<std::size_t>(stride)) {
      const Eigen::Vector2f& p = body[e];
      const double cpx = c * p.x(), spy = s * p.y(), spx = s * p.x(), cpy = c * p.y();
      for (int i = 0; i < n; ++i) cu[i] = axisCell(xs[i] + cpx - spy, inverseResolution_);
      for (int j = 0; j < n; ++j) cv[j] = axisCell(ys[j] + spx + cpy, inverseResolution_);
      for (int i = 0; i < n; ++i) {
        if (i == 0 || cu[i].index != cu[i - 1].index) {
          for (int j = 0; j < n; ++j) {
            float* d = &q[static_cast<std::size_t>(j) * 4];
            if (j > 0 && cv[j].index == cv[j - 1].index) {
              qj[j] = qj[j - 1];
            } else {
              corners(cu[i].index, cv[j].index, d);
              qj[j] = d;
            }
          }
        }
        const double a = cu[i].fraction;
        double bottom = 0.0, top = 0.0;
        for (int j = 0; j < n; ++j) {
          // distance(x, y)'s bilinear interpolation (cells → metres); its interpolation
          // along x depends only on a and the corners, so j's of one cell share it.
          const float* d = qj[j];
          if (j == 0 || d != qj[j - 1]) {
            bottom = d[0] + a * (d[1] - d[0]);
            top = d[2] + a * (d[3] - d[2]);
          }
          const double b = cv[j].fraction;
          const double dist = (bottom + b * (top - bottom)) * resolution_;
          out[(static_cast<std::size_t>(i) * n + j) * n + (l + k)] += scale * dist * dist;
        }
      }
    }
  }
}

}  // namespace pfslam
