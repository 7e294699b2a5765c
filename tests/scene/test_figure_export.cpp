// Figure files: PNG size, pixels and DPI chunk; SVG well-formed with drawing and text
// elements; PDF header and pages; atomic writes leave no temporary files.
#include <QFile>
#include <QXmlStreamReader>
#include <QtTest>

#include <fstream>
#include <iterator>

#include <opencv2/imgcodecs.hpp>

#include "common/error.h"
#include "scene/figure_export.h"
#include "scene/map_scene.h"
#include "scene/offscreen_render.h"
#include "scene_fixtures.h"
#include "support/temp_dir.h"

using namespace pfslam;
using namespace pfslam::test;

namespace {

std::string readAll(const std::filesystem::path& p) {
  std::ifstream in(p, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

std::size_t fileCount(const std::filesystem::path& dir) {
  return static_cast<std::size_t>(std::distance(std::filesystem::directory_iterator(dir),
                                                std::filesystem::directory_iterator()));
}

}  // namespace

class TestFigureExport : public QObject {
  Q_OBJECT

 private slots:
  void pngHasSizePixelsAndDpi() {
    TempDir dir;
    MapScene scene;
    scene.setOptions(plainOptions());
    scene.update(SceneInput{makeBlockSnapshot(), nullptr, {}, nullptr});
    const Bounds2 box{0.0, 10.0, 0.0, 10.0};
    scene.fitCamera(box);
    const cv::Mat rgb = renderToImage(scene, 320, 240);
    const auto target = dir.path() / "map.png";
    writePng(rgb, target, 300.0);
    QCOMPARE(fileCount(dir.path()), std::size_t{1});
    const cv::Mat bgr = cv::imread(target.string(), cv::IMREAD_COLOR);
    QCOMPARE(bgr.cols, 320);
    QCOMPARE(bgr.rows, 240);
    const cv::Point block = worldToPixel(box, 320, 240, 3.0, 3.0);
    const cv::Point unknown = worldToPixel(box, 320, 240, 8.0, 5.0);
    QVERIFY(bgr.at<cv::Vec3b>(block.y, block.x)[1] <= 5);
    QVERIFY(std::abs(bgr.at<cv::Vec3b>(unknown.y, unknown.x)[1] - 127) <= 4);
    // pHYs: 300 dpi = 11811 pixels per metre in x and y, unit byte 1.
    const std::string bytes = readAll(target);
    const std::size_t at = bytes.find("pHYs");
    QVERIFY(at != std::string::npos && at < bytes.find("IDAT"));
    const auto u32 = [&](std::size_t i) {
      return (static_cast<unsigned char>(bytes[i]) << 24) |
             (static_cast<unsigned char>(bytes[i + 1]) << 16) |
             (static_cast<unsigned char>(bytes[i + 2]) << 8) |
             static_cast<unsigned char>(bytes[i + 3]);
    };
    QCOMPARE(u32(at + 4), 11811);
    QCOMPARE(u32(at + 8), 11811);
    QCOMPARE(static_cast<int>(bytes[at + 12]), 1);
  }

  void svgIsXmlWithImageAndLegendText() {
    TempDir dir;
    MapScene scene;
    scene.update(SceneInput{makeBlockSnapshot(), nullptr, {}, nullptr});
    scene.fitCamera();
    const auto target = dir.path() / "map.svg";
    writeVectorFigure({scene.renderer()}, 400, 300, VectorFormat::Svg, target);
    QCOMPARE(fileCount(dir.path()), std::size_t{1});
    QFile file(QString::fromStdString(target.string()));
    QVERIFY(file.open(QIODevice::ReadOnly));
    QXmlStreamReader xml(&file);
    QString root;
    int images = 0;
    QString href;
    QStringList texts;
    while (!xml.atEnd()) {
      if (xml.readNext() != QXmlStreamReader::StartElement) continue;
      const QString name = xml.name().toString();
      if (root.isEmpty()) root = name;
      if (name == "image") {
        ++images;
        href = xml.attributes().value("xlink:href").toString();
      }
      if (name == "text") texts << xml.readElementText(QXmlStreamReader::IncludeChildElements);
    }
    QVERIFY2(!xml.hasError(), qPrintable(xml.errorString()));
    QCOMPARE(root, QString("svg"));
    QCOMPARE(images, 1);  // the render, embedded as a PNG data URI
    QVERIFY(href.startsWith("data:image/png;base64,"));
    const QByteArray png = QByteArray::fromBase64(href.mid(22).toLatin1());
    const std::vector<unsigned char> bytes(png.begin(), png.end());
    const cv::Mat decoded = cv::imdecode(bytes, cv::IMREAD_COLOR);
    QCOMPARE(decoded.cols, 400);
    QCOMPARE(decoded.rows, 300);
    QVERIFY2(texts.join('|').contains("Particle filter"), qPrintable(texts.join('|')));
    QVERIFY(texts.join('|').contains(" m"));  // the scale bar label
  }

  void pdfHasHeaderAndPage() {
    TempDir dir;
    MapScene scene;
    scene.update(SceneInput{makeBlockSnapshot(), nullptr, {}, nullptr});
    scene.fitCamera();
    const auto target = dir.path() / "map.pdf";
    writeVectorFigure({scene.renderer()}, 400, 300, VectorFormat::Pdf, target);
    QCOMPARE(fileCount(dir.path()), std::size_t{1});
    const std::string pdf = readAll(target);
    QVERIFY(pdf.rfind("%PDF-", 0) == 0);
    QVERIFY(pdf.find("/Type /Page") != std::string::npos ||
            pdf.find("/Type/Page") != std::string::npos);
    QVERIFY(pdf.find("%%EOF") != std::string::npos);
  }

  void unwritableTargetThrowsAndKeepsNothing() {
    TempDir dir;
    const cv::Mat rgb(10, 10, CV_8UC3, cv::Scalar(1, 2, 3));
    const auto blocker = dir.path() / "file";
    std::ofstream(blocker) << "x";
    // A path under a regular file cannot be created.
    QVERIFY_THROWS_EXCEPTION(Error, writePng(rgb, blocker / "map.png"));
    QVERIFY_THROWS_EXCEPTION(Error, writePng(cv::Mat(), dir.path() / "empty.png"));
    QCOMPARE(fileCount(dir.path()), std::size_t{1});
  }
};

QTEST_GUILESS_MAIN(TestFigureExport)
#include "test_figure_export.moc"
