#include "texture/texture_export.h"

#include <string_view>
#include <vector>

#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include "common/atomic_file.h"
#include "common/error.h"

namespace pfslam {

cv::Mat textureToBgra(const TextureImage& t) {
  cv::Mat bgra;
  if (t.colour.empty()) return cv::Mat(0, 0, CV_8UC4);
  cv::cvtColor(t.colour, bgra, cv::COLOR_BGR2BGRA);
  cv::Mat alpha =
      t.observed.empty() ? cv::Mat(t.colour.size(), CV_8UC1, cv::Scalar(255)) : t.observed;
  cv::insertChannel(alpha, bgra, 3);
  cv::flip(bgra, bgra, 0);
  return bgra;
}

void writeTexturePng(const std::filesystem::path& file, const TextureImage& texture) {
  const cv::Mat image = textureToBgra(texture);
  if (image.empty()) throw Error(file.string() + ": the texture map is empty");
  std::vector<unsigned char> png;
  if (!cv::imencode(".png", image, png)) throw Error(file.string() + ": PNG encoding failed");
  writeFileAtomically(file,
                      std::string_view(reinterpret_cast<const char*>(png.data()), png.size()));
}

}  // namespace pfslam
