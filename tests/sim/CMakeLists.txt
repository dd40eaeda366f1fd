# tests of sim/: one folder per sub-library
ldtrack_add_test(sim_world_test SOURCES world/ground_truth_test.cpp LIBS ldtrack_sim)
foreach(sub crowd lighting camera_model dataset humanoid)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${sub}/CMakeLists.txt)
    add_subdirectory(${sub})
  endif()
endforeach()
