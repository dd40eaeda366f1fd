# ldtrack_tracker_core: boxes, IoU and the one assignment solver; no LibTorch, no OpenCV, so the
# evaluator can use them without pulling in the networks.
ldtrack_add_library(ldtrack_tracker_core
  core/box.cpp
  core/hungarian.cpp
  core/greedy_nms.cpp)
target_link_libraries(ldtrack_tracker_core PUBLIC ldtrack_common)

# ldtrack_baselines: the detectors (simulator, HOG), the Kalman filters and the baseline trackers
# (SORT, ByteTrack, DeepSORT with a pluggable appearance embedder and the colour-histogram one)
# and the camera-motion estimate; OpenCV and Eigen, no LibTorch, so their tests and tools build
# and link without it.
ldtrack_add_library(ldtrack_baselines
  kalman/sort_kalman.cpp
  kalman/xyah_kalman.cpp
  sort/sort_tracker.cpp
  deepsort/deepsort_tracker.cpp
  bytetrack/bytetrack_tracker.cpp
  reid/color_histogram_embedder.cpp
  reid/embedding_separation.cpp
  detection/sim_detector.cpp
  detection/hog_detector.cpp
  motion/camera_motion.cpp)
target_link_libraries(ldtrack_baselines PUBLIC ldtrack_tracker_core ldtrack_common Eigen3::Eigen
  opencv_core opencv_imgproc opencv_objdetect opencv_video opencv_calib3d)

# ldtrack_tracker_config: LDTrack's configuration (the weights' JSON, the track-management
# overrides a run config gives) without LibTorch, so the run-config reader builds without it.
ldtrack_add_library(ldtrack_tracker_config ldtrack/config.cpp)
target_link_libraries(ldtrack_tracker_config PUBLIC ldtrack_common nlohmann_json::nlohmann_json)

if(NOT LDTRACK_WITH_TORCH)
  return()
endif()

# ldtrack_tracker: the LibTorch layer on top: LDTrack (network, training, track management), the
# re-ID CNN and its data, the compute-thread choice, and the factory that builds any tracker by
# name; knows nothing of MuJoCo.
ldtrack_add_library(ldtrack_tracker
  ldtrack/box_ops.cpp
  ldtrack/image_input.cpp
  ldtrack/backbone.cpp
  ldtrack/deformable_attention.cpp
  ldtrack/deformable_sampling_cpu.cpp
  ldtrack/sfen.cpp
  ldtrack/lfen.cpp
  ldtrack/diffusion.cpp
  ldtrack/hard_negatives.cpp
  ldtrack/itrn.cpp
  ldtrack/network.cpp
  ldtrack/weights.cpp
  ldtrack/track_manager.cpp
  ldtrack/zoom_crop.cpp
  ldtrack/ld_tracker.cpp
  ldtrack/set_loss.cpp
  ldtrack/centre_heatmap.cpp
  ldtrack/mot_data.cpp
  ldtrack/trainer.cpp
  ldtrack/training_run.cpp
  reid/embedder_factory.cpp
  reid/reid_dataset.cpp
  reid/reid_net.cpp
  reid/reid_check.cpp
  runtime/compute_threads.cpp
  runtime/compute_device.cpp
  factory/tracker_factory.cpp)
target_link_libraries(ldtrack_tracker PUBLIC ldtrack_tracker_config ldtrack_baselines ldtrack_motchallenge ldtrack_tracker_core ldtrack_line_chart ldtrack_common)
target_link_libraries(ldtrack_tracker PUBLIC ${OpenCV_LIBS} ${TORCH_LIBRARIES} ${CMAKE_DL_LIBS})
target_compile_definitions(ldtrack_tracker PRIVATE LDTRACK_SOURCE_ROOT_DIR="${LDTRACK_SOURCE_ROOT}")
