#include "scene/detail/colour_maps.h"

#include <algorithm>
#include <array>
#include <cmath>

#include <vtkLookupTable.h>

namespace pfslam::detail {
namespace {

constexpr int kOccupancyEntries = 1024;

double entryLogOdds(int i) {
  const double step = 2.0 * kLogOddsRange / kOccupancyEntries;
  return -kLogOddsRange + (i + 0.5) * step;
}

vtkSmartPointer<vtkLookupTable> makeOccupancyTable() {
  auto lut = vtkSmartPointer<vtkLookupTable>::New();
  lut->SetNumberOfTableValues(kOccupancyEntries);
  lut->SetRange(-kLogOddsRange, kLogOddsRange);
  return lut;
}

}  // namespace

vtkSmartPointer<vtkLookupTable> makeProbabilityLut() {
  auto lut = makeOccupancyTable();
  for (int i = 0; i < kOccupancyEntries; ++i) {
    const double p = 1.0 / (1.0 + std::exp(-entryLogOdds(i)));
    lut->SetTableValue(i, 1.0 - p, 1.0 - p, 1.0 - p, 1.0);
  }
  lut->Build();
  return lut;
}

vtkSmartPointer<vtkLookupTable> makeThresholdLut(double freeThreshold, double occupiedThreshold) {
  auto lut = makeOccupancyTable();
  for (int i = 0; i < kOccupancyEntries; ++i) {
    const double p = 1.0 / (1.0 + std::exp(-entryLogOdds(i)));
    const double grey = p < freeThreshold ? 1.0 : (p > occupiedThreshold ? 0.0 : 0.5);
    lut->SetTableValue(i, grey, grey, grey, 1.0);
  }
  lut->Build();
  return lut;
}

vtkSmartPointer<vtkLookupTable> makeViridisLut(int entries) {
  // viridis at t = 0, 1/8, ..., 1 (#440154 ... #FDE725; van der Walt & Smith, the
  // matplotlib 2.0 default map), linearly interpolated.
  static constexpr std::array<std::array<double, 3>, 9> kStops{{{0.267, 0.004, 0.329},
                                                                {0.282, 0.157, 0.471},
                                                                {0.243, 0.290, 0.537},
                                                                {0.192, 0.408, 0.557},
                                                                {0.149, 0.510, 0.557},
                                                                {0.122, 0.620, 0.537},
                                                                {0.208, 0.718, 0.475},
                                                                {0.427, 0.804, 0.349},
                                                                {0.992, 0.906, 0.145}}};
  auto lut = vtkSmartPointer<vtkLookupTable>::New();
  lut->SetNumberOfTableValues(entries);
  for (int i = 0; i < entries; ++i) {
    const double t = entries > 1 ? static_cast<double>(i) / (entries - 1) : 0.0;
    const double s = t * (kStops.size() - 1);
    const std::size_t k = std::min<std::size_t>(static_cast<std::size_t>(s), kStops.size() - 2);
    const double f = s - k;
    std::array<double, 3> c{};
    for (int j = 0; j < 3; ++j) c[j] = (1.0 - f) * kStops[k][j] + f * kStops[k + 1][j];
    lut->SetTableValue(i, c[0], c[1], c[2], 1.0);
  }
  lut->Build();
  return lut;
}

}  // namespace pfslam::detail
