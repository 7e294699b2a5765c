#pragma once
// Small 2D shapes shared by the robot, particle and legend symbols.
#include <vtkSmartPointer.h>

class vtkPolyData;

namespace pfslam::detail {

// A filled dart (concave triangle) of length 1 pointing along +x, centred on the
// origin, in the z = 0 plane.
vtkSmartPointer<vtkPolyData> makeDart();
// Legend symbols centred on the origin: a horizontal bar and a dot (small rectangle).
vtkSmartPointer<vtkPolyData> makeLineSymbol();
vtkSmartPointer<vtkPolyData> makeDotSymbol();

}  // namespace pfslam::detail
