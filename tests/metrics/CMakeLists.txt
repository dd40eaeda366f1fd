ldtrack_add_test(metrics_test
  SOURCES clear_mot_test.cpp preprocessing_test.cpp properties_test.cpp
          breakdown_test.cpp tud_campus_test.cpp sparse_matching_test.cpp
          frame_assignment_test.cpp
  LIBS ldtrack_metrics opencv_imgcodecs)

# end to end through the ldtrack binary
if(LDTRACK_WITH_TORCH)
  ldtrack_add_test(metrics_cli_eval_test SOURCES cli_eval_test.cpp LIBS ldtrack_common nlohmann_json::nlohmann_json)
  target_compile_definitions(metrics_cli_eval_test PRIVATE LDTRACK_BINARY="$<TARGET_FILE:ldtrack>")
  add_dependencies(metrics_cli_eval_test ldtrack)
endif()

# speed target (not a ctest): all metrics on 10,000 frames x 20 objects
if(LDTRACK_BUILD_BENCHMARKS)
  find_package(benchmark REQUIRED)
  add_executable(metrics_benchmark metrics_benchmark.cpp)
  target_compile_options(metrics_benchmark PRIVATE ${LDTRACK_WARNINGS})
  target_link_libraries(metrics_benchmark PRIVATE ldtrack_metrics benchmark::benchmark)
endif()
