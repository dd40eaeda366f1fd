ldtrack_add_test(sim_humanoid_test MUJOCO SOURCES humanoid_test.cpp LIBS ldtrack_sim)
