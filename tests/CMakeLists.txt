# Unit tests mirror the source folders; the whole-scenario regression tier (ldtrack regress
# --tier short) is registered in tests/scenarios/regress.
include(GoogleTest)

# the sanitizer build: leaks kept by third-party libraries (Mesa) are suppressed, nothing else
set(LDTRACK_TEST_ENVIRONMENT "")
if(LDTRACK_SANITIZE)
  set(LDTRACK_TEST_ENVIRONMENT
      "LSAN_OPTIONS=suppressions=${LDTRACK_SOURCE_ROOT}/tests/sanitizer/lsan.supp:print_suppressions=0")
endif()

# ldtrack_add_test(NAME [MUJOCO] SOURCES... LIBS lib...) : one gtest executable registered with
# ctest; MUJOCO adds the guard that fails a test on any MuJoCo warning (common/mujoco_warning_guard.h)
function(ldtrack_add_test name)
  cmake_parse_arguments(T "MUJOCO" "" "SOURCES;LIBS" ${ARGN})
  if(T_MUJOCO)
    list(APPEND T_SOURCES ${LDTRACK_SOURCE_ROOT}/tests/common/mujoco_warning_guard.cpp)
    list(APPEND T_LIBS $<TARGET_FILE:mujoco::mujoco>)
  endif()
  add_executable(${name} ${T_SOURCES})
  target_compile_options(${name} PRIVATE ${LDTRACK_WARNINGS})
  target_link_libraries(${name} PRIVATE ${T_LIBS} GTest::gtest_main)
  target_compile_definitions(${name} PRIVATE
    LDTRACK_SOURCE_DIR="${LDTRACK_SOURCE_ROOT}" LDTRACK_TEST_DATA_DIR="${LDTRACK_SOURCE_ROOT}/tests/data")
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60
    PROPERTIES LABELS unit ENVIRONMENT "${LDTRACK_TEST_ENVIRONMENT}")
endfunction()

add_subdirectory(common)
add_subdirectory(robot)
add_subdirectory(scenes)
add_subdirectory(sim)
add_subdirectory(motchallenge)
add_subdirectory(metrics)
add_subdirectory(tracker)
add_subdirectory(scenarios)
