# ldtrack_tracker_core: boxes, IoU and the one assignment solver; no LibTorch, no OpenCV, so the
# evaluator can use them without pulling in the networks.
ldtrack_add_library(ldtrack_tracker_core
  core/box.cpp
  core/hungarian.cpp)
target_link_libraries(ldtrack_tracker_core PUBLIC ldtrack_common)

# ldtrack_tracker: detections, baseline trackers, LDTrack; knows nothing of MuJoCo.
ldtrack_add_library(ldtrack_tracker
  ldtrack/config.cpp
  ldtrack/box_ops.cpp
  ldtrack/backbone.cpp
  ldtrack/deformable_attention.cpp
  ldtrack/sfen.cpp
  ldtrack/lfen.cpp
  ldtrack/diffusion.cpp
  ldtrack/itrn.cpp
  ldtrack/network.cpp
  ldtrack/weights.cpp
  ldtrack/track_manager.cpp
  ldtrack/ld_tracker.cpp
  ldtrack/set_loss.cpp
  ldtrack/mot_data.cpp
  ldtrack/trainer.cpp
  core/tracker_factory.cpp
  kalman/sort_kalman.cpp
  kalman/xyah_kalman.cpp
  sort/sort_tracker.cpp
  deepsort/deepsort_tracker.cpp
  bytetrack/bytetrack_tracker.cpp
  reid/color_histogram_embedder.cpp
  reid/embedder_factory.cpp
  reid/reid_dataset.cpp
  reid/reid_net.cpp
  detection/sim_detector.cpp
  detection/hog_detector.cpp
  runtime/compute_threads.cpp)
target_link_libraries(ldtrack_tracker PUBLIC ldtrack_motchallenge ldtrack_tracker_core ldtrack_common Eigen3::Eigen)
target_link_libraries(ldtrack_tracker PUBLIC ${OpenCV_LIBS} ${TORCH_LIBRARIES} ${CMAKE_DL_LIBS})
target_compile_definitions(ldtrack_tracker PRIVATE LDTRACK_SOURCE_ROOT_DIR="${LDTRACK_SOURCE_ROOT}")
