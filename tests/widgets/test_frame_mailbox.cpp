// FrameMailbox: latest wins, one notification per unread batch, across threads.
#include <QtTest>

#include <thread>

#include "workbench/frame_mailbox.h"

using namespace pfslam;

namespace {
RunFramePtr frameAt(std::size_t done) {
  auto f = std::make_shared<RunFrame>();
  f->done = done;
  return f;
}
}  // namespace

class TestFrameMailbox : public QObject {
  Q_OBJECT
 private slots:
  void latestWins() {
    FrameMailbox box;
    QVERIFY(box.post(frameAt(1)));   // first post notifies
    QVERIFY(!box.post(frameAt(2)));  // unread: no second notification
    QVERIFY(!box.post(frameAt(3)));
    QCOMPARE(box.take()->done, std::size_t{3});
    QCOMPARE(box.take(), RunFramePtr());
    QCOMPARE(box.peek()->done, std::size_t{3});
    QVERIFY(box.post(frameAt(4)));  // after a take, the next post notifies again
  }

  void concurrentPostsNeverLoseTheLast() {
    FrameMailbox box;
    constexpr std::size_t kFrames = 20000;
    std::size_t notifications = 0;
    std::thread writer([&] {
      for (std::size_t i = 1; i <= kFrames; ++i)
        if (box.post(frameAt(i))) ++notifications;
    });
    std::size_t last = 0;
    while (last < kFrames) {
      if (RunFramePtr f = box.take()) {
        QVERIFY(f->done > last);  // frames only move forward
        last = f->done;
      }
    }
    writer.join();
    QCOMPARE(last, kFrames);
    QVERIFY(notifications >= 1);
  }
};

QTEST_GUILESS_MAIN(TestFrameMailbox)
#include "test_frame_mailbox.moc"
