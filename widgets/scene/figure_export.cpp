#include "scene/figure_export.h"

#include <cmath>
#include <cstdint>
#include <cstring>
#include <fstream>
#include <iterator>
#include <string>

#include <vtkGL2PSExporter.h>
#include <vtkNew.h>
#include <vtkRenderWindow.h>
#include <zlib.h>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include "common/atomic_file.h"
#include "common/error.h"
#include "scene/detail/offscreen_window.h"
#include "scene/offscreen_render.h"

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

// RFC 4648 base64 (for the data: URI of the image embedded in SVG files).
std::string base64(const std::vector<unsigned char>& bytes) {
  static constexpr char kAlphabet[] =
      "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
  std::string out;
  out.reserve((bytes.size() + 2) / 3 * 4);
  for (std::size_t i = 0; i < bytes.size(); i += 3) {
    const std::uint32_t n = (std::uint32_t{bytes[i]} << 16) |
                            (i + 1 < bytes.size() ? std::uint32_t{bytes[i + 1]} << 8 : 0u) |
                            (i + 2 < bytes.size() ? std::uint32_t{bytes[i + 2]} : 0u);
    out += kAlphabet[(n >> 18) & 63];
    out += kAlphabet[(n >> 12) & 63];
    out += i + 1 < bytes.size() ? kAlphabet[(n >> 6) & 63] : '=';
    out += i + 2 < bytes.size() ? kAlphabet[n & 63] : '=';
  }
  return out;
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
  if (format == VectorFormat::Pdf) {
    commitTemporary(written, target);
    return;
  }
  // Debian's GL2PS has no PNG support and leaves raster layers (and, offscreen, the
  // geometry) out of SVG: embed the full render as a PNG image under GL2PS's text,
  // which stays as (transparent, searchable) SVG text.
  std::ifstream in(written, std::ios::binary);
  std::string svg{std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
  in.close();
  std::filesystem::remove(written, ec);
  const std::vector<unsigned char> png = encodePng(renderToImage(renderers, width, height), 96.0);
  const std::string image = "<image x=\"0\" y=\"0\" width=\"" + std::to_string(width) +
                            "\" height=\"" + std::to_string(height) +
                            "\" xlink:href=\"data:image/png;base64," + base64(png) + "\"/>\n";
  const std::size_t group = svg.find("<g>");
  if (group == std::string::npos)
    throw Error("GL2PS wrote no SVG group for '" + target.string() + "'");
  svg.insert(group + 4, image);
  for (std::size_t at = svg.find("<text "); at != std::string::npos;
       at = svg.find("<text ", at + 6))
    svg.insert(at + 6, "fill-opacity=\"0\" ");
  writeFileAtomically(target, svg);
}

}  // namespace pfslam
