#include "texture/texture_feed.h"

#include <algorithm>
#include <chrono>

#include "texture/texture_mapper.h"

namespace pfslam {
namespace {

using Clock = std::chrono::steady_clock;

double msSince(Clock::time_point start) {
  return std::chrono::duration<double, std::milli>(Clock::now() - start).count();
}

bool hasImage(const RgbdFrame& f) {
  return !f.disparity.empty() || !f.disparityPath.empty();
}
bool hasImage(const StereoFrame& f) {
  return !f.left.empty() || !f.leftPath.empty();
}

// A texture mapper when texturing is on and the dataset has images its robot model is
// calibrated for; null otherwise.
std::unique_ptr<TextureMapper> makeMapper(const TextureOptions& options, double resolution,
                                          const Dataset& d) {
  const RobotModel& r = d.robot;
  const auto any = [](const auto& frames) {
    return std::any_of(frames.begin(), frames.end(), [](const auto& f) { return hasImage(f); });
  };
  const bool rgbd = any(d.rgbd) && r.depthCameraToBody && r.depthIntrinsics;
  const bool stereo = any(d.stereo) && r.stereo && r.stereoToBody;
  if (!options.enabled || (!rgbd && !stereo)) return nullptr;
  TextureOptions t = options;
  t.resolution = resolution;  // texture cells = occupancy cells
  return std::make_unique<TextureMapper>(t, r);
}

}  // namespace

TextureFeed::TextureFeed() = default;
TextureFeed::~TextureFeed() = default;
TextureFeed::TextureFeed(TextureFeed&&) noexcept = default;
TextureFeed& TextureFeed::operator=(TextureFeed&&) noexcept = default;

void TextureFeed::reset(const TextureOptions& options, double resolution,
                        const DatasetPtr& dataset) {
  dataset_ = dataset;
  mapper_ = dataset_ ? makeMapper(options, resolution, *dataset_) : nullptr;
  pending_.clear();
}

double TextureFeed::onImage(const Event& event, bool scanBefore, const Pose2& pose) {
  if (!mapper_) return 0.0;
  const bool scanAfter = !dataset_->scans.empty() && dataset_->scans.back().t > event.t;
  if (scanBefore && scanAfter) {
    pending_.push_back(event);  // mapped when the next scan has its pose
    return 0.0;
  }
  const auto start = Clock::now();
  integrate(event, pose);
  return msSince(start);
}

double TextureFeed::flush(const TimedPose& a, const TimedPose& b) {
  if (pending_.empty()) return 0.0;
  const auto start = Clock::now();
  for (const Event& e : pending_) {
    const double s = b.t > a.t ? std::clamp((e.t - a.t) / (b.t - a.t), 0.0, 1.0) : 1.0;
    integrate(e, interpolate(a.pose, b.pose, s));
  }
  pending_.clear();
  return msSince(start);
}

std::shared_ptr<const TextureImage> TextureFeed::image() const {
  return mapper_ ? mapper_->image() : nullptr;
}

void TextureFeed::integrate(const Event& event, const Pose2& bodyPose) {
  if (event.kind == EventKind::Rgbd) {
    const RgbdFrame& f = dataset_->rgbd.at(event.index);
    if (hasImage(f)) mapper_->integrateRgbd(f, bodyPose);
  } else if (event.kind == EventKind::Stereo) {
    const StereoFrame& f = dataset_->stereo.at(event.index);
    if (hasImage(f)) mapper_->integrateStereo(f, bodyPose);
  }
}

}  // namespace pfslam
