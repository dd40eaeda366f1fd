# tests of sim/: one folder per sub-library
foreach(sub crowd lighting camera_model dataset humanoid ground_truth world)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${sub}/CMakeLists.txt)
    add_subdirectory(${sub})
  endif()
endforeach()

if(LDTRACK_BUILD_BENCHMARKS)
  find_package(benchmark REQUIRED)
  add_executable(render_benchmark render/render_benchmark.cpp)
  target_compile_options(render_benchmark PRIVATE ${LDTRACK_WARNINGS})
  target_link_libraries(render_benchmark PRIVATE ldtrack_sim benchmark::benchmark)
endif()
