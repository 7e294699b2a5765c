#include "scene/figure_export.h"

#include <cmath>
#include <cstdint>
#include <cstring>

#include <vtkGL2PSExporter.h>
#include <vtkNew.h>
#include <vtkRenderWindow.h>
#include <zlib.h>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include "common/atomic_file.h"
#include "common/error.h"
#include "scene/detail/offscreen_window.h"

namespace pfslam {
namespace {

void appendBigEndian(std::vector<unsigned char>& out, std::uint32_t v) {
  for (int shift = 24; shift >= 0; shift -= 8)
    out.push_back(static_cast<unsigned char>(v >> shift));
}

// A PNG pHYs chunk (PNG spec 11.3.5.3): pixels per metre in x and y, unit = metre.
std::vector<unsigned char> physChunk(double dpi) {
  const auto ppm = static_cast<std::uint32_t>(std::lround(dpi / 0.0254));
  std::vector<unsigned char> chunk;
  appendBigEndian(chunk, 9);
  const std::size_t typeStart = chunk.size();
  for (char c : {'p', 'H', 'Y', 's'}) chunk.push_back(static_cast<unsigned char>(c));
  appendBigEndian(chunk, ppm);
  appendBigEndian(chunk, ppm);
  chunk.push_back(1);
  const uLong crc = crc32(crc32(0L, Z_NULL, 0), chunk.data() + typeStart,
                          static_cast<uInt>(chunk.size() - typeStart));
  appendBigEndian(chunk, static_cast<std::uint32_t>(crc));
  return chunk;
}

}  // namespace

std::vector<unsigned char> encodePng(const cv::Mat& rgb, double dpi) {
  if (rgb.empty() || rgb.type() != CV_8UC3)
    throw Error("encodePng expects a non-empty CV_8UC3 RGB image");
  cv::Mat bgr;
  cv::cvtColor(rgb, bgr, cv::COLOR_RGB2BGR);
  std::vector<unsigned char> png;
  if (!cv::imencode(".png", bgr, png)) throw Error("PNG encoding failed");
  // Signature (8 bytes) + IHDR (4 length + 4 type + 13 data + 4 CRC): pHYs goes after it.
  constexpr std::size_t kAfterIhdr = 8 + 25;
  if (dpi > 0.0 && png.size() > kAfterIhdr) {
    const std::vector<unsigned char> phys = physChunk(dpi);
    png.insert(png.begin() + kAfterIhdr, phys.begin(), phys.end());
  }
  return png;
}

void writePng(const cv::Mat& rgb, const std::filesystem::path& target, double dpi) {
  const std::vector<unsigned char> png = encodePng(rgb, dpi);
  writeFileAtomically(target,
                      std::string_view(reinterpret_cast<const char*>(png.data()), png.size()));
}

void writeVectorFigure(const std::vector<vtkRenderer*>& renderers, int width, int height,
                       VectorFormat format, const std::filesystem::path& target) {
  std::error_code ec;
  if (!target.parent_path().empty()) std::filesystem::create_directories(target.parent_path(), ec);
  const char* extension = format == VectorFormat::Svg ? ".svg" : ".pdf";
  // GL2PS appends the extension to its prefix: write <tmp>.svg, then rename it over target.
  std::filesystem::path prefix = temporarySibling(target);
  prefix.replace_extension();
  const std::filesystem::path written = prefix.string() + extension;
  vtkSmartPointer<vtkRenderWindow> window = detail::makeOffscreenWindow(renderers, width, height);
  window->Render();
  vtkNew<vtkGL2PSExporter> exporter;
  exporter->SetRenderWindow(window);
  if (format == VectorFormat::Svg)
    exporter->SetFileFormatToSVG();
  else
    exporter->SetFileFormatToPDF();
  exporter->CompressOff();
  exporter->DrawBackgroundOn();
  exporter->TextAsPathOff();
  exporter->SetSortToBSP();
  exporter->SetFilePrefix(prefix.c_str());
  exporter->Write();
  detail::detachRenderers(window, renderers);
  if (!std::filesystem::exists(written) || std::filesystem::file_size(written, ec) == 0) {
    std::filesystem::remove(written, ec);
    throw Error("GL2PS export failed for '" + target.string() + "'");
  }
  commitTemporary(written, target);
}

}  // namespace pfslam
