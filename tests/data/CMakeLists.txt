# Test suites for core/data/ (the tests mirror core/).
pfslam_add_test(test_event_stream SOURCES test_event_stream.cpp LIBS pfslam_data LABELS core TIMEOUT 30)
