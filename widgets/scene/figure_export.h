#pragma once
// Figure files: PNG (chosen pixel size, DPI recorded in the pHYs chunk), and SVG/PDF
// through VTK's GL2PS exporter. PDF: GL2PS output as is. SVG: Debian's GL2PS cannot
// embed images, so the render is embedded as a PNG <image> under GL2PS's text
// elements (kept as transparent, searchable SVG text).
// Every file is written atomically (common/atomic_file.h). Errors throw pfslam::Error
// naming the file.
#include <filesystem>
#include <vector>

#include <opencv2/core.hpp>

class vtkRenderer;

namespace pfslam {

enum class VectorFormat { Svg, Pdf };

// Writes an RGB image (as returned by renderToImage) as PNG with `dpi` pixels per inch.
void writePng(const cv::Mat& rgb, const std::filesystem::path& target, double dpi = 150.0);

// Encodes an RGB image as PNG bytes with a pHYs chunk for `dpi`.
std::vector<unsigned char> encodePng(const cv::Mat& rgb, double dpi);

// Renders `renderers` offscreen at width × height and writes a vector file.
void writeVectorFigure(const std::vector<vtkRenderer*>& renderers, int width, int height,
                       VectorFormat format, const std::filesystem::path& target);

}  // namespace pfslam
