#include "scene/detail/texture_layer.h"

#include <vtkImageActor.h>
#include <vtkImageData.h>
#include <vtkImageProperty.h>
#include <vtkPointData.h>
#include <vtkRenderer.h>
#include <vtkUnsignedCharArray.h>

namespace pfslam::detail {

TextureLayer::TextureLayer(double z) : z_(z) {
  actor_->SetInputData(image_);
  actor_->GetProperty()->SetInterpolationTypeToNearest();
  actor_->VisibilityOff();
}

TextureLayer::~TextureLayer() = default;

void TextureLayer::addTo(vtkRenderer* renderer) {
  renderer->AddViewProp(actor_);
}

void TextureLayer::set(const std::shared_ptr<const TextureImage>& texture) {
  if (texture == texture_) return;
  texture_ = texture;
  const bool valid =
      texture_ && !texture_->colour.empty() && texture_->colour.type() == CV_8UC3 &&
      (texture_->observed.empty() || (texture_->observed.type() == CV_8UC1 &&
                                      texture_->observed.size() == texture_->colour.size()));
  if (!valid) {
    texture_.reset();
    actor_->VisibilityOff();
    return;
  }
  const int w = texture_->colour.cols, h = texture_->colour.rows;
  const double r = texture_->resolution;
  image_->SetDimensions(w, h, 1);
  image_->SetSpacing(r, r, 1.0);
  image_->SetOrigin(texture_->originX + 0.5 * r, texture_->originY + 0.5 * r, z_);
  vtkNew<vtkUnsignedCharArray> rgba;
  rgba->SetNumberOfComponents(4);
  rgba->SetNumberOfTuples(static_cast<vtkIdType>(w) * h);
  unsigned char* out = rgba->GetPointer(0);
  // Row 0 of the texture is at world y = originY, as is VTK's first image row.
  for (int row = 0; row < h; ++row) {
    const auto* bgr = texture_->colour.ptr<cv::Vec3b>(row);
    const unsigned char* seen = texture_->observed.empty() ? nullptr : texture_->observed.ptr(row);
    for (int col = 0; col < w; ++col, out += 4) {
      out[0] = bgr[col][2];
      out[1] = bgr[col][1];
      out[2] = bgr[col][0];
      out[3] = seen == nullptr || seen[col] ? 255 : 0;
    }
  }
  image_->GetPointData()->SetScalars(rgba);
  image_->Modified();
  actor_->SetVisibility(visible_);
}

void TextureLayer::setStyle(double opacity, bool visible) {
  visible_ = visible && opacity > 0.0;
  actor_->GetProperty()->SetOpacity(opacity);
  actor_->SetVisibility(visible_ && texture_ != nullptr);
}

Bounds2 TextureLayer::bounds() const {
  Bounds2 b;
  if (!texture_) return b;
  b.include(texture_->originX, texture_->originY);
  b.include(texture_->originX + texture_->colour.cols * texture_->resolution,
            texture_->originY + texture_->colour.rows * texture_->resolution);
  return b;
}

}  // namespace pfslam::detail
