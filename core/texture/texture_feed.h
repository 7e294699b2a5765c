#pragma once
// TextureFeed: gives a dataset's camera frames (RGB-D or stereo) to a TextureMapper at
// the body pose the filter estimates for them — the texture-mapping step of the
// ECE276A particle-filter SLAM report (floor pixels projected from the best particle's
// pose). A frame between two scans waits for the next scan's pose and is mapped at the
// pose interpolated, by time, between the two scans around it; a frame before the first
// scan or after the last is mapped at once at the pose given with it. Shared by the
// "pf" and "rbpf" engines.
#include <memory>
#include <vector>

#include "data/dataset.h"
#include "data/event_stream.h"
#include "geometry/pose2.h"
#include "texture/texture_options.h"

namespace pfslam {

class TextureMapper;
struct TextureImage;

class TextureFeed {
 public:
  TextureFeed();
  ~TextureFeed();
  TextureFeed(TextureFeed&&) noexcept;
  TextureFeed& operator=(TextureFeed&&) noexcept;

  // Starts over on `dataset` with texture cells of `resolution` metres (the map's).
  // Inactive when texturing is off, there is no dataset, or its images lack the
  // calibration its robot model needs (depth camera, or stereo rig).
  void reset(const TextureOptions& options, double resolution, const DatasetPtr& dataset);
  bool active() const { return mapper_ != nullptr; }
  bool pending() const { return !pending_.empty(); }

  // An EventKind::Rgbd or ::Stereo event at the current `pose` (world, body frame);
  // `scanBefore`: a scan already has a pose. Returns the wall time spent, milliseconds.
  double onImage(const Event& event, bool scanBefore, const Pose2& pose);
  // The scan `b` just got its pose, `a` is the scan before it: maps the waiting frames.
  // Returns the wall time spent, milliseconds.
  double flush(const TimedPose& a, const TimedPose& b);

  // The texture so far (null before anything was mapped or when inactive).
  std::shared_ptr<const TextureImage> image() const;

 private:
  void integrate(const Event& event, const Pose2& bodyPose);

  DatasetPtr dataset_;
  std::unique_ptr<TextureMapper> mapper_;
  std::vector<Event> pending_;
};

}  // namespace pfslam
