# Test suites for widgets/ are registered here with pfslam_add_test().
pfslam_add_test(test_snapshot_history SOURCES test_snapshot_history.cpp
  LIBS pfslam_widgets LABELS widgets TIMEOUT 60)
pfslam_add_test(test_frame_mailbox SOURCES test_frame_mailbox.cpp
  LIBS pfslam_widgets LABELS widgets TIMEOUT 60)
pfslam_add_test(test_panels SOURCES test_panels.cpp
  LIBS pfslam_widgets LABELS widgets TIMEOUT 120 GL)
target_compile_definitions(test_panels PRIVATE PFSLAM_SOURCE_DIR_FOR_TESTS="${PROJECT_SOURCE_DIR}")
# The main window on a CARMEN log written by the test: drag and drop, saved geometry and
# recent list, preset on open, relations, engine choice, closing mid-run (also the
# suite run under ASan: see tests/widgets/lsan.supp).
pfslam_add_test(test_main_window SOURCES test_main_window.cpp
  LIBS pfslam_widgets LABELS widgets TIMEOUT 600 GL)
# The Sweeps dock on a sweep folder written by the test (table, filter, figures, hand-over).
pfslam_add_test(test_sweeps_panel SOURCES test_sweeps_panel.cpp
  LIBS pfslam_workbench_test_support LABELS widgets sweep TIMEOUT 120 GL)
# Issue 15 defect 1: export → restart → run → export, five times, on the main window;
# the map view keeps its pixels (also run under ASan).
pfslam_add_test(test_export_restart SOURCES test_export_restart.cpp
  LIBS pfslam_widgets opencv_imgcodecs opencv_imgproc LABELS widgets TIMEOUT 600 GL)
# Issue 15: fit side by side, fit on open, follow, one-key shortcuts in number fields,
# the plots' time cursor and click-to-seek.
pfslam_add_test(test_workbench_views SOURCES test_workbench_views.cpp
  LIBS pfslam_workbench_test_support LABELS widgets TIMEOUT 600 GL)
# The run-cost estimate and the question before a heavy run (run_cost_guard.h).
pfslam_add_test(test_run_cost_guard SOURCES test_run_cost_guard.cpp
  LIBS pfslam_widgets LABELS widgets TIMEOUT 60 GL)
# Issue 15: run history (saved to the project folder, listed again by a new window), A/B
# on the map and in the Error plot with scores side by side, parameters re-applied.
pfslam_add_test(test_runs_panel SOURCES test_runs_panel.cpp
  LIBS pfslam_workbench_test_support LABELS widgets TIMEOUT 600 GL)
# Issue 15: an unusable laser (dead reckoning alone, the reason said), no grey square for an
# unobserved grid, ucsd_pr2 (no LiDAR; needs ../shared/data), the window at 1024 × 700.
pfslam_add_test(test_workbench_datasets SOURCES test_workbench_datasets.cpp
  LIBS pfslam_workbench_test_support LABELS widgets TIMEOUT 600 GL)
