# ldtrack_tracker: detections, baseline trackers, LDTrack; knows nothing of MuJoCo.
ldtrack_add_library(ldtrack_tracker
  core/box.cpp
  core/hungarian.cpp)
target_link_libraries(ldtrack_tracker PUBLIC ldtrack_common Eigen3::Eigen)
