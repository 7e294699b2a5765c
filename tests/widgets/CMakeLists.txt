# Test suites for widgets/ are registered here with pfslam_add_test().
pfslam_add_test(test_snapshot_history SOURCES test_snapshot_history.cpp
  LIBS pfslam_widgets LABELS widgets TIMEOUT 60)
pfslam_add_test(test_frame_mailbox SOURCES test_frame_mailbox.cpp
  LIBS pfslam_widgets LABELS widgets TIMEOUT 60)
pfslam_add_test(test_panels SOURCES test_panels.cpp
  LIBS pfslam_widgets LABELS widgets TIMEOUT 120 GL)
# The main window on a CARMEN log written by the test: drag and drop, saved geometry and
# recent list, preset on open, relations, engine choice, closing mid-run (also the
# suite run under ASan: see tests/widgets/lsan.supp).
pfslam_add_test(test_main_window SOURCES test_main_window.cpp
  LIBS pfslam_widgets LABELS widgets TIMEOUT 600 GL)
# The run-cost estimate and the question before a heavy run (run_cost_guard.h).
pfslam_add_test(test_run_cost_guard SOURCES test_run_cost_guard.cpp
  LIBS pfslam_widgets LABELS widgets TIMEOUT 60 GL)
