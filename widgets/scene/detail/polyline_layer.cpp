#include "scene/detail/polyline_layer.h"

#include <vtkActor.h>
#include <vtkCellArray.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>
#include <vtkPolyDataMapper.h>
#include <vtkProperty.h>
#include <vtkRenderer.h>

#include <opencv2/imgproc.hpp>

namespace pfslam::detail {
namespace {

// Douglas–Peucker through OpenCV (Douglas & Peucker, Cartographica 1973), on an open
// curve, keeping every pose within `tolerance` metres of the drawn line.
// cv::approxPolyDP's final clean-up pass drops further near-collinear points, which
// moves the line by up to ≈ 3× its epsilon on jittery trajectories (15 mm at 5 mm on
// the Intel pf estimate), so it gets a third of the tolerance (then 4.0 mm worst on
// Intel, 3.1 mm on the demo; 68 % and 73 % of the poses kept). Its first segment joins
// the two end points; when they coincide (a trajectory that returns exactly to its
// start) the curve is split at the point farthest from the start first.
std::vector<cv::Point2f> simplify(const std::vector<cv::Point2f>& path, double tolerance) {
  if (path.size() <= 2) return path;
  if (path.front() != path.back()) {
    std::vector<cv::Point2f> kept;
    cv::approxPolyDP(path, kept, tolerance / 3.0, false);
    return kept;
  }
  std::size_t far = 0;
  double farthest = -1.0;
  for (std::size_t i = 0; i < path.size(); ++i) {
    const double d = cv::norm(path[i] - path.front());
    if (d > farthest) farthest = d, far = i;
  }
  if (farthest <= 0.0) return {path.front(), path.back()};
  std::vector<cv::Point2f> head = simplify({path.begin(), path.begin() + far + 1}, tolerance);
  const std::vector<cv::Point2f> tail = simplify({path.begin() + far, path.end()}, tolerance);
  head.insert(head.end(), tail.begin() + 1, tail.end());
  return head;
}

}  // namespace

PolylineLayer::PolylineLayer(double z) : z_(z) {
  vtkNew<vtkPolyDataMapper> mapper;
  mapper->SetInputData(polyData_);
  mapper->ScalarVisibilityOff();
  actor_->SetMapper(mapper);
  actor_->GetProperty()->LightingOff();
  actor_->VisibilityOff();
}

PolylineLayer::~PolylineLayer() = default;

void PolylineLayer::addTo(vtkRenderer* renderer) {
  renderer->AddActor(actor_);
}

void PolylineLayer::set(const std::vector<TimedPose>& poses) {
  // Points relative to the first pose, in float (sub-micrometre over kilometres).
  const double x0 = poses.empty() ? 0.0 : poses.front().pose.x;
  const double y0 = poses.empty() ? 0.0 : poses.front().pose.y;
  std::vector<cv::Point2f> path;
  path.reserve(poses.size());
  bounds_ = Bounds2{};
  for (const TimedPose& p : poses) {
    path.emplace_back(static_cast<float>(p.pose.x - x0), static_cast<float>(p.pose.y - y0));
    bounds_.include(p.pose.x, p.pose.y);
  }
  // Wide lines cost per vertex on every frame (VTK expands them in a geometry shader,
  // on the CPU under llvmpipe): draw the poses the eye can tell apart.
  const std::vector<cv::Point2f> kept = simplify(path, kSimplifyTolerance);
  vtkNew<vtkPoints> points;
  points->SetDataTypeToDouble();
  points->SetNumberOfPoints(static_cast<vtkIdType>(kept.size()));
  for (std::size_t i = 0; i < kept.size(); ++i)
    points->SetPoint(static_cast<vtkIdType>(i), x0 + kept[i].x, y0 + kept[i].y, z_);
  vtkNew<vtkCellArray> lines;
  if (kept.size() >= 2) {
    lines->InsertNextCell(static_cast<vtkIdType>(kept.size()));
    for (std::size_t i = 0; i < kept.size(); ++i) lines->InsertCellPoint(static_cast<vtkIdType>(i));
  }
  polyData_->SetPoints(points);
  polyData_->SetLines(lines);
  polyData_->Modified();
  actor_->SetVisibility(visible_ && kept.size() >= 2);
}

std::vector<std::array<double, 2>> PolylineLayer::drawnPoints() const {
  std::vector<std::array<double, 2>> out(static_cast<std::size_t>(polyData_->GetNumberOfPoints()));
  for (std::size_t i = 0; i < out.size(); ++i) {
    double p[3];
    polyData_->GetPoint(static_cast<vtkIdType>(i), p);
    out[i] = {p[0], p[1]};
  }
  return out;
}

void PolylineLayer::setStyle(const Rgb& colour, double widthPixels, bool visible) {
  visible_ = visible;
  actor_->GetProperty()->SetColor(colour[0], colour[1], colour[2]);
  actor_->GetProperty()->SetLineWidth(static_cast<float>(widthPixels));
  actor_->SetVisibility(visible_ && polyData_->GetNumberOfPoints() >= 2);
}

}  // namespace pfslam::detail
