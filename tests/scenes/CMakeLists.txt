ldtrack_add_test(scenes_test MUJOCO SOURCES scene_library_test.cpp LIBS ldtrack_scenes)
