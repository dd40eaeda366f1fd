# MuJoCo only here (the robot library emits MJCF text). Debian's mujoco::mujoco target lists
# /usr/include/libqhull_r/, which is not installed, so MUJOCO links the library file itself.
ldtrack_add_test(robot_test MUJOCO
  SOURCES base_motion_test.cpp camera_spec_test.cpp mjcf_writer_test.cpp robot_model_test.cpp
  LIBS ldtrack_robot)
