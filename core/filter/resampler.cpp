#include "filter/resampler.h"

#include <algorithm>

namespace pfslam {
namespace {

// Walks the cumulative weights with the ascending positions `u` (in [0, 1)).
void drawAtPositions(const std::vector<double>& w, const std::vector<double>& u,
                     std::vector<std::size_t>& out) {
  out.clear();
  std::size_t i = 0;
  double cumulative = w.empty() ? 0.0 : w[0];
  for (double position : u) {
    while (position >= cumulative && i + 1 < w.size()) cumulative += w[++i];
    out.push_back(i);
  }
}

}  // namespace

void resampleIndices(const std::vector<double>& weights, std::size_t n, ResampleMethod method,
                     RandomStream& random, std::vector<std::size_t>& out) {
  std::vector<double> u(n);
  const double step = 1.0 / static_cast<double>(n);
  switch (method) {
    case ResampleMethod::Multinomial:
      for (double& x : u) x = random.uniform();
      std::sort(u.begin(), u.end());
      break;
    case ResampleMethod::Stratified:
      for (std::size_t k = 0; k < n; ++k) u[k] = (static_cast<double>(k) + random.uniform()) * step;
      break;
    case ResampleMethod::Systematic: {
      const double offset = random.uniform();
      for (std::size_t k = 0; k < n; ++k) u[k] = (static_cast<double>(k) + offset) * step;
      break;
    }
  }
  drawAtPositions(weights, u, out);
}

std::size_t firstDrawOf(const std::vector<std::size_t>& drawn, std::size_t index) {
  const auto it = std::find(drawn.begin(), drawn.end(), index);
  return it == drawn.end() ? 0 : static_cast<std::size_t>(it - drawn.begin());
}

}  // namespace pfslam
