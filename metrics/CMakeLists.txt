# ldtrack_metrics: MOTChallenge evaluation (TrackEval-exact CLEAR MOT, Identity, HOTA, Count),
# breakdowns by ground-truth attributes and per-person timelines.
ldtrack_add_library(ldtrack_metrics
  preprocessing.cpp
  frame_assignment.cpp
  clear_mot.cpp
  sparse_matching.cpp
  identity.cpp
  hota.cpp
  sequence_metrics.cpp
  combine.cpp
  breakdown.cpp
  timeline_plot.cpp
  dataset_layout.cpp
  evaluation.cpp
  report.cpp)
target_link_libraries(ldtrack_metrics
  PUBLIC ldtrack_motchallenge ldtrack_tracker_core ldtrack_common nlohmann_json::nlohmann_json
  PRIVATE opencv_core opencv_imgproc opencv_imgcodecs)
