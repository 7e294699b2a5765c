# Test suites for widgets/ are registered here with pfslam_add_test().
pfslam_add_test(test_snapshot_history SOURCES test_snapshot_history.cpp
  LIBS pfslam_widgets LABELS widgets TIMEOUT 60)
pfslam_add_test(test_frame_mailbox SOURCES test_frame_mailbox.cpp
  LIBS pfslam_widgets LABELS widgets TIMEOUT 60)
pfslam_add_test(test_panels SOURCES test_panels.cpp
  LIBS pfslam_widgets LABELS widgets TIMEOUT 120 GL)
