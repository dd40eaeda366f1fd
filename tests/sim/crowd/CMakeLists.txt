ldtrack_add_test(crowd_test SOURCES social_force_test.cpp LIBS ldtrack_crowd)
if(LDTRACK_BUILD_BENCHMARKS)
  find_package(benchmark REQUIRED)
  # Google Benchmark program (not a ctest): crowd step cost at 10, 50, 200 agents
  add_executable(crowd_benchmark crowd_benchmark.cpp)
  target_compile_options(crowd_benchmark PRIVATE ${LDTRACK_WARNINGS})
  target_link_libraries(crowd_benchmark PRIVATE ldtrack_crowd benchmark::benchmark)
endif()
