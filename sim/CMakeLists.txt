# sim/: world assembly (MJCF), humanoids, crowd motion, lighting, OSMesa renderer, camera
# effects, ground truth. Sub-libraries with no MuJoCo dependency come first.
if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/crowd/CMakeLists.txt)
  add_subdirectory(crowd)
endif()
add_subdirectory(lighting)
add_subdirectory(camera_model)

ldtrack_add_library(ldtrack_sim
  world/mujoco_handles.cpp
  world/mujoco_warnings.cpp
  world/world_builder.cpp
  render/osmesa_context.cpp
  render/render_quality.cpp
  render/renderer.cpp
  humanoid/appearance.cpp
  humanoid/humanoid_body.cpp
  humanoid/humanoid_rig.cpp
  ground_truth/camera_view.cpp
  ground_truth/ground_truth.cpp
  ground_truth/image_appearance.cpp
  dataset/frame_record.cpp
  dataset/mot_sequence_writer.cpp
  simulation.cpp)
# OSMesa before MuJoCo so that GL entry points resolve to Mesa's software renderer
target_link_libraries(ldtrack_sim PUBLIC
  ldtrack_motchallenge ldtrack_crowd ldtrack_lighting ldtrack_camera_model ldtrack_scenes ldtrack_robot ldtrack_common
  PkgConfig::OSMESA mujoco::mujoco ${OpenCV_LIBS} Eigen3::Eigen nlohmann_json::nlohmann_json)
