ldtrack_add_test(tracker_core_test SOURCES core/box_test.cpp core/hungarian_test.cpp LIBS ldtrack_tracker)
