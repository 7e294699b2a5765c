#include "sweep/plot_canvas.h"

#include <cstdio>
#include <sstream>
#include <vector>

#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include "common/atomic_file.h"
#include "common/error.h"

namespace pfslam::sweep {
namespace {

std::string hex(Rgb c) {
  char buf[8];
  std::snprintf(buf, sizeof buf, "#%02x%02x%02x", c.r, c.g, c.b);
  return buf;
}

std::string escapeXml(const std::string& s) {
  std::string out;
  for (char ch : s) {
    switch (ch) {
      case '<':
        out += "&lt;";
        break;
      case '>':
        out += "&gt;";
        break;
      case '&':
        out += "&amp;";
        break;
      case '"':
        out += "&quot;";
        break;
      default:
        out += ch;
    }
  }
  return out;
}

class SvgCanvas : public PlotCanvas {
 public:
  SvgCanvas(int w, int h) : w_(w), h_(h) {}
  void line(double x0, double y0, double x1, double y1, Rgb c, double width) override {
    body_ << "<line x1=\"" << x0 << "\" y1=\"" << y0 << "\" x2=\"" << x1 << "\" y2=\"" << y1
          << "\" stroke=\"" << hex(c) << "\" stroke-width=\"" << width << "\"/>\n";
  }
  void rect(double x, double y, double w, double h, Rgb fill) override {
    body_ << "<rect x=\"" << x << "\" y=\"" << y << "\" width=\"" << w << "\" height=\"" << h
          << "\" fill=\"" << hex(fill) << "\"/>\n";
  }
  void circle(double x, double y, double r, Rgb fill) override {
    body_ << "<circle cx=\"" << x << "\" cy=\"" << y << "\" r=\"" << r << "\" fill=\"" << hex(fill)
          << "\"/>\n";
  }
  void text(double x, double y, const std::string& s, double size, int anchor, Rgb c) override {
    static const char* anchors[] = {"start", "middle", "end"};
    body_ << "<text x=\"" << x << "\" y=\"" << y << "\" font-family=\"sans-serif\" font-size=\""
          << size << "\" text-anchor=\"" << anchors[anchor] << "\" fill=\"" << hex(c) << "\">"
          << escapeXml(s) << "</text>\n";
  }
  void save(const std::filesystem::path& file) const override {
    writeFileAtomically(file, [&](std::ostream& out) {
      out << "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"" << w_ << "\" height=\"" << h_
          << "\" viewBox=\"0 0 " << w_ << ' ' << h_ << "\">\n"
          << "<rect width=\"100%\" height=\"100%\" fill=\"#ffffff\"/>\n"
          << body_.str() << "</svg>\n";
    });
  }

 private:
  int w_, h_;
  std::ostringstream body_;
};

class PngCanvas : public PlotCanvas {
 public:
  PngCanvas(int w, int h) : image_(h, w, CV_8UC3, cv::Scalar(255, 255, 255)) {}
  void line(double x0, double y0, double x1, double y1, Rgb c, double width) override {
    cv::line(image_, pt(x0, y0), pt(x1, y1), bgr(c), std::max(1, int(width + 0.5)), cv::LINE_AA, 4);
  }
  void rect(double x, double y, double w, double h, Rgb fill) override {
    cv::rectangle(image_, pt(x, y), pt(x + w, y + h), bgr(fill), cv::FILLED, cv::LINE_8, 4);
  }
  void circle(double x, double y, double r, Rgb fill) override {
    cv::circle(image_, pt(x, y), int(r * 16), bgr(fill), cv::FILLED, cv::LINE_AA, 4);
  }
  void text(double x, double y, const std::string& s, double size, int anchor, Rgb c) override {
    const double scale = size / 32.0;  // Hershey simplex glyphs are wide: match SVG text widths
    int baseline = 0;
    const cv::Size extent = cv::getTextSize(s, cv::FONT_HERSHEY_SIMPLEX, scale, 1, &baseline);
    const double left = x - (anchor == 1 ? extent.width / 2.0 : anchor == 2 ? extent.width : 0.0);
    cv::putText(image_, s, cv::Point(int(left), int(y)), cv::FONT_HERSHEY_SIMPLEX, scale, bgr(c), 1,
                cv::LINE_AA);
  }
  void save(const std::filesystem::path& file) const override {
    std::vector<uchar> png;
    if (!cv::imencode(".png", image_, png)) throw Error(file.string() + ": PNG encoding failed");
    writeFileAtomically(file,
                        std::string_view(reinterpret_cast<const char*>(png.data()), png.size()));
  }

 private:
  static cv::Point pt(double x, double y) { return {int(x * 16), int(y * 16)}; }  // 4 fraction bits
  static cv::Scalar bgr(Rgb c) { return {double(c.b), double(c.g), double(c.r)}; }
  cv::Mat image_;
};

}  // namespace

std::unique_ptr<PlotCanvas> makeSvgCanvas(int width, int height) {
  return std::make_unique<SvgCanvas>(width, height);
}
std::unique_ptr<PlotCanvas> makePngCanvas(int width, int height) {
  return std::make_unique<PngCanvas>(width, height);
}

}  // namespace pfslam::sweep
