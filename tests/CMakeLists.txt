# Unit tests mirror the source folders; the whole-scenario regression tier (ldtrack regress
# --tier short) is registered in tests/scenarios/regress.
include(GoogleTest)

# ldtrack_add_test(NAME SOURCES... LIBS lib...) : one gtest executable registered with ctest
function(ldtrack_add_test name)
  cmake_parse_arguments(T "" "" "SOURCES;LIBS" ${ARGN})
  add_executable(${name} ${T_SOURCES})
  target_compile_options(${name} PRIVATE ${LDTRACK_WARNINGS})
  target_link_libraries(${name} PRIVATE ${T_LIBS} GTest::gtest_main)
  target_compile_definitions(${name} PRIVATE
    LDTRACK_SOURCE_DIR="${LDTRACK_SOURCE_ROOT}" LDTRACK_TEST_DATA_DIR="${LDTRACK_SOURCE_ROOT}/tests/data")
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60 PROPERTIES LABELS unit)
endfunction()

add_subdirectory(common)
add_subdirectory(robot)
add_subdirectory(scenes)
add_subdirectory(sim)
add_subdirectory(motchallenge)
add_subdirectory(metrics)
add_subdirectory(tracker)
add_subdirectory(scenarios)
