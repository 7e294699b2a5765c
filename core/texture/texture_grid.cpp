#include "texture/texture_grid.h"

#include <algorithm>

#include "common/error.h"

namespace pfslam {

TextureGrid::TextureGrid(double resolution, TextureOptions::Blend blend, double growMargin)
    : res_(resolution), blend_(blend), margin_(growMargin) {
  if (!(resolution > 0.0)) throw ConfigError("texture.resolution: expected a positive number");
}

void TextureGrid::cover(double xMin, double yMin, double xMax, double yMax) {
  const auto cell = [this](double v) { return static_cast<std::int64_t>(std::floor(v / res_)); };
  const std::int64_t c0 = cell(xMin), c1 = cell(xMax), r0 = cell(yMin), r1 = cell(yMax);
  if (!empty() && c0 >= col0_ && r0 >= row0_ && c1 < col0_ + width_ && r1 < row0_ + height_) {
    return;
  }
  const auto m = static_cast<std::int64_t>(std::ceil(margin_ / res_));
  std::int64_t nc0 = c0 - m, nr0 = r0 - m, nc1 = c1 + m, nr1 = r1 + m;
  if (!empty()) {
    nc0 = std::min(nc0, col0_);
    nr0 = std::min(nr0, row0_);
    nc1 = std::max(nc1, col0_ + width_ - 1);
    nr1 = std::max(nr1, row0_ + height_ - 1);
  }
  const std::int64_t w = nc1 - nc0 + 1, h = nr1 - nr0 + 1;
  if (w > 100000 || h > 100000) {
    throw DataError("texture grid: points span " + std::to_string(w) + " × " + std::to_string(h) +
                    " cells; expected at most 100000 per side (a pose far off the map?)");
  }
  cv::Mat mean(static_cast<int>(h), static_cast<int>(w), CV_32FC3, cv::Scalar::all(0));
  cv::Mat count(static_cast<int>(h), static_cast<int>(w), CV_32SC1, cv::Scalar::all(0));
  cv::Mat stamp(static_cast<int>(h), static_cast<int>(w), CV_32SC1, cv::Scalar::all(-1));
  if (!empty()) {
    const cv::Rect old(static_cast<int>(col0_ - nc0), static_cast<int>(row0_ - nr0), width_,
                       height_);
    mean_.copyTo(mean(old));
    count_.copyTo(count(old));
    stamp_.copyTo(stamp(old));
  }
  mean_ = mean;
  count_ = count;
  stamp_ = stamp;
  col0_ = nc0;
  row0_ = nr0;
  width_ = static_cast<int>(w);
  height_ = static_cast<int>(h);
}

void TextureGrid::beginFrame() {
  ++frame_;
  cellsWritten_ = 0;
}

std::shared_ptr<const TextureImage> TextureGrid::image() const {
  auto out = std::make_shared<TextureImage>();
  out->originX = originX();
  out->originY = originY();
  out->resolution = res_;
  if (empty()) {
    out->colour = cv::Mat(0, 0, CV_8UC3);
    out->observed = cv::Mat(0, 0, CV_8UC1);
    return out;
  }
  mean_.convertTo(out->colour, CV_8UC3);  // rounds to nearest, saturates
  out->observed = count_ > 0;             // 255 where observed, else 0
  return out;
}

}  // namespace pfslam
