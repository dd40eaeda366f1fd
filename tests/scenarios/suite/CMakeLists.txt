# the scenario suite: every file loads, lighting follows its schedule, determinism, crowd density
ldtrack_add_test(scenarios_suite_test MUJOCO SOURCES suite_test.cpp LIBS ldtrack_scenarios)
if(LDTRACK_BUILD_BENCHMARKS)
  find_package(benchmark REQUIRED)
  add_executable(generation_benchmark generation_benchmark.cpp)
  target_compile_options(generation_benchmark PRIVATE ${LDTRACK_WARNINGS})
  target_compile_definitions(generation_benchmark PRIVATE LDTRACK_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  target_link_libraries(generation_benchmark PRIVATE ldtrack_scenarios benchmark::benchmark)
endif()
# the suite's error taxonomy script (Python, standard library only): its detection ceiling
find_package(Python3 REQUIRED COMPONENTS Interpreter)
add_test(NAME SuiteScripts.ErrorTaxonomyDetectionCeiling
         COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/error_taxonomy_test.py
                 ${LDTRACK_SOURCE_ROOT}/scenarios/suite)
set_tests_properties(SuiteScripts.ErrorTaxonomyDetectionCeiling PROPERTIES LABELS unit)
