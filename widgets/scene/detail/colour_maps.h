#pragma once
// Lookup tables of the map view (private to pfslam_scene).
#include <vtkSmartPointer.h>

class vtkLookupTable;

namespace pfslam::detail {

// Log-odds range covered by the occupancy lookup tables; values outside are clamped
// (|l| = 8 is p = 0.9997).
inline constexpr double kLogOddsRange = 8.0;

// Grey = 1 - p(occupied), p = 1 / (1 + exp(-l)), over l in [-kLogOddsRange, kLogOddsRange].
vtkSmartPointer<vtkLookupTable> makeProbabilityLut();
// White where p < freeThreshold, black where p > occupiedThreshold, mid grey otherwise.
vtkSmartPointer<vtkLookupTable> makeThresholdLut(double freeThreshold, double occupiedThreshold);
// Perceptually uniform viridis map (matplotlib's, sampled at 9 control points).
vtkSmartPointer<vtkLookupTable> makeViridisLut(int entries = 256);

}  // namespace pfslam::detail
