// VtkViewWidget in a shown window: the grabbed frame and the painted widget have the
// known scene's pixels, a hidden view renders too; wheel, drag and double click change
// the camera as documented; figure exports (their own offscreen windows) between frames
// leave the view rendering the same pixels (issue 15, defect 1).
#include <QApplication>
#include <QMouseEvent>
#include <QWheelEvent>
#include <QtTest>

#include <vtkCamera.h>
#include <vtkRenderer.h>

#include "bridge/vtk_view_widget.h"
#include "scene/map_scene.h"
#include "scene/offscreen_render.h"
#include "scene_fixtures.h"

using namespace pfslam;
using namespace pfslam::test;

namespace {

const Bounds2 kBox{0.0, 10.0, 0.0, 10.0};

int greyAt(const QImage& image, double x, double y) {
  const cv::Point p = worldToPixel(kBox, image.width(), image.height(), x, y);
  return qGray(image.pixel(p.x, p.y));
}

// Mean absolute grey-level difference of two frames of the same size (255 when the
// sizes differ).
double meanDifference(const QImage& a, const QImage& b) {
  if (a.size() != b.size() || a.isNull()) return 255.0;
  double sum = 0.0;
  for (int y = 0; y < a.height(); ++y)
    for (int x = 0; x < a.width(); ++x)
      sum += std::abs(qGray(a.pixel(x, y)) - qGray(b.pixel(x, y)));
  return sum / (static_cast<double>(a.width()) * a.height());
}

}  // namespace

class TestVtkViewWidget : public QObject {
  Q_OBJECT

 public:
  static void initMain() { VtkViewWidget::setDefaultSurfaceFormat(); }

 private slots:
  void init() {
    scene_ = std::make_unique<MapScene>();
    scene_->setOptions(plainOptions());
    scene_->update(SceneInput{makeBlockSnapshot(), nullptr, {}, nullptr});
    view_ = std::make_unique<VtkViewWidget>();
    view_->setRenderer(scene_->renderer());
    view_->setFitFunction([this](vtkRenderer*) { scene_->fitCamera(kBox); });
    view_->resize(320, 240);
    view_->show();
    QVERIFY(QTest::qWaitForWindowExposed(view_.get()));
    view_->fitView();
  }

  void cleanup() {
    view_.reset();
    scene_.reset();
  }

  void grabbedFrameShowsTheScene() {
    const QImage image = view_->grabImage();
    QCOMPARE(image.width(), qRound(320 * view_->devicePixelRatioF()));
    QVERIFY(greyAt(image, 3.0, 3.0) <= 5);                  // occupied block
    QVERIFY(greyAt(image, 1.0, 1.0) >= 250);                // free
    QVERIFY(std::abs(greyAt(image, 8.0, 5.0) - 127) <= 4);  // unknown
    const cv::Point p = worldToPixel(kBox, image.width(), image.height(), 3.0, 8.5);
    const QColor c = image.pixelColor(p.x, p.y);
    QVERIFY(colourDistance(cv::Vec3b(c.red(), c.green(), c.blue()), ScenePalette{}.pfTrajectory) <=
            20);
  }

  void paintedWidgetShowsTheScene() {
    // What the window shows: the widget painted through Qt's raster backing store.
    const QImage image = view_->grab().toImage();
    QCOMPARE(image.width(), qRound(320 * view_->devicePixelRatioF()));
    QVERIFY(greyAt(image, 3.0, 3.0) <= 5);
    QVERIFY(greyAt(image, 1.0, 1.0) >= 250);
    QVERIFY(std::abs(greyAt(image, 8.0, 5.0) - 127) <= 4);
  }

  void hiddenViewRendersOffscreen() {
    // The context draws on an offscreen surface: a view never shown still renders.
    MapScene scene;
    scene.setOptions(plainOptions());
    scene.update(SceneInput{makeBlockSnapshot(), nullptr, {}, nullptr});
    VtkViewWidget hidden;
    hidden.setRenderer(scene.renderer());
    hidden.setFitFunction([&scene](vtkRenderer*) { scene.fitCamera(kBox); });
    hidden.resize(200, 150);
    hidden.fitView();
    const QImage image = hidden.grabImage();
    QVERIFY(hidden.hasContext());
    QCOMPARE(image.size(), QSize(200, 150));
    QVERIFY(greyAt(image, 3.0, 3.0) <= 5);
    QVERIFY(greyAt(image, 1.0, 1.0) >= 250);
    hidden.removeRenderer(scene.renderer());
  }

  void wheelZoomsAndDoubleClickFits() {
    view_->grabImage();
    vtkCamera* camera = scene_->renderer()->GetActiveCamera();
    const double fitted = camera->GetParallelScale();
    QSignalSpy changed(view_.get(), &VtkViewWidget::cameraChanged);
    const QPointF centre(160, 120);
    QWheelEvent wheel(centre, view_->mapToGlobal(centre), QPoint(), QPoint(0, 120), Qt::NoButton,
                      Qt::NoModifier, Qt::NoScrollPhase, false);
    QApplication::sendEvent(view_.get(), &wheel);
    QVERIFY(std::abs(camera->GetParallelScale() - fitted / 1.2) < 1e-9);
    QCOMPARE(changed.count(), 1);
    // Zoomed in on the view centre (5, 5): the block corner pixel moved outwards.
    QTest::mouseDClick(view_.get(), Qt::LeftButton, Qt::NoModifier, QPoint(160, 120));
    view_->grabImage();
    QVERIFY(std::abs(camera->GetParallelScale() - fitted) < 1e-9);
  }

  void leftDragPans() {
    view_->grabImage();
    vtkCamera* camera = scene_->renderer()->GetActiveCamera();
    double before[3], after[3];
    camera->GetFocalPoint(before);
    const double metresPerPixel =
        2.0 * camera->GetParallelScale() / (240 * view_->devicePixelRatioF());
    auto send = [&](QEvent::Type type, QPointF pos, Qt::MouseButtons buttons) {
      QMouseEvent e(type, pos, view_->mapToGlobal(pos), Qt::LeftButton, buttons, Qt::NoModifier);
      QApplication::sendEvent(view_.get(), &e);
    };
    send(QEvent::MouseButtonPress, {100, 100}, Qt::LeftButton);
    send(QEvent::MouseMove, {140, 80}, Qt::LeftButton);
    send(QEvent::MouseButtonRelease, {140, 80}, Qt::NoButton);
    camera->GetFocalPoint(after);
    const double dpr = view_->devicePixelRatioF();
    // Dragged 40 px right and 20 px up: the world follows, the camera moves left/down.
    QVERIFY(std::abs((before[0] - after[0]) - 40 * dpr * metresPerPixel) < 1e-6);
    QVERIFY(std::abs((before[1] - after[1]) - 20 * dpr * metresPerPixel) < 1e-6);
    // The occupied block's centre moved by the same amount on screen.
    const QImage image = view_->grabImage();
    const cv::Point p = worldToPixel(kBox, image.width(), image.height(), 3.0, 3.0);
    QVERIFY(qGray(image.pixel(p.x + qRound(40 * dpr), p.y - qRound(20 * dpr))) <= 5);
  }

  void viewKeepsRenderingAcrossFigureExports() {
    // Export → new data → export, five times (the workbench's export → restart → run →
    // export): each export renders its own MapScene offscreen; the live view must keep
    // its context and its graphics resources and show the pixels it showed before.
    const RoomRun room = makeRoomRun();
    const SceneInput block{makeBlockSnapshot(), nullptr, {}, nullptr};
    const SceneInput full{room.primary, room.compared, {}, room.groundTruth};
    SceneOptions everything;  // particles, scan, robot, legend, scale bar: every layer
    scene_->setOptions(everything);
    auto shown = [&](const SceneInput& input) {
      scene_->update(input);
      view_->fitView();
      return view_->grabImage();
    };
    const QImage blockReference = shown(block);
    const QImage fullReference = shown(full);
    for (int cycle = 0; cycle < 5; ++cycle) {
      MapScene figure;
      figure.setOptions(everything);
      figure.update(full);
      figure.fitCamera();
      const cv::Mat exported = renderToImage(figure, 800, 600);
      QCOMPARE(exported.cols, 800);
      QVERIFY2(meanDifference(shown(block), blockReference) < 1.0,
               qPrintable(QString("cycle %1: block scene after export").arg(cycle)));
      QVERIFY2(meanDifference(shown(full), fullReference) < 1.0,
               qPrintable(QString("cycle %1: room scene after export").arg(cycle)));
    }
  }

 private:
  std::unique_ptr<MapScene> scene_;
  std::unique_ptr<VtkViewWidget> view_;
};

QTEST_MAIN(TestVtkViewWidget)
#include "test_vtk_view_widget.moc"
