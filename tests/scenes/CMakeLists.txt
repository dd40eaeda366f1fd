ldtrack_add_test(scenes_test SOURCES scene_library_test.cpp LIBS ldtrack_scenes mujoco::mujoco)
