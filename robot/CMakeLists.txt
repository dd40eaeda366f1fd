# ldtrack_robot: the four-camera service robot (URDF), its urdfdom loader, the MJCF body writer and
# the base motion patterns. Emits MJCF text; does not link MuJoCo.

# the default URDF is embedded into the library, so it is found from any working directory
set(LDTRACK_ROBOT_URDF_FILE ${CMAKE_CURRENT_SOURCE_DIR}/urdf/service_robot.urdf)
file(READ ${LDTRACK_ROBOT_URDF_FILE} LDTRACK_ROBOT_URDF_TEXT)
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${LDTRACK_ROBOT_URDF_FILE})
configure_file(default_robot_urdf.cpp.in ${CMAKE_CURRENT_BINARY_DIR}/default_robot_urdf.cpp @ONLY)

ldtrack_add_library(ldtrack_robot
  base_motion.cpp
  camera_spec.cpp
  mjcf_writer.cpp
  robot_model.cpp
  ${CMAKE_CURRENT_BINARY_DIR}/default_robot_urdf.cpp)
target_include_directories(ldtrack_robot SYSTEM PRIVATE ${urdfdom_INCLUDE_DIRS})
target_link_libraries(ldtrack_robot
  PUBLIC ldtrack_common Eigen3::Eigen
  PRIVATE ${urdfdom_LIBRARIES} PkgConfig::TINYXML)
