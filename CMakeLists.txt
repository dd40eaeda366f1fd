# LDTrack test bed: one build, one library target per top-level folder.
cmake_minimum_required(VERSION 3.18)
project(ldtrack_testbed VERSION 0.1.0 LANGUAGES C CXX)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

option(LDTRACK_BUILD_TESTS "Build the unit and scenario tests" ON)
option(LDTRACK_BUILD_BENCHMARKS "Build the Google Benchmark programs" ON)

# warnings for our own code (third-party headers are included as SYSTEM by their targets)
set(LDTRACK_WARNINGS -Wall -Wextra -Wpedantic -Wno-unused-parameter)
option(LDTRACK_WERROR "treat warnings in the project's own code as errors (CI turns it on)" OFF)
if(LDTRACK_WERROR)
  list(APPEND LDTRACK_WARNINGS -Werror)
endif()

# The LibTorch layer (LDTrack, the re-ID CNN), the scenario runner and the ldtrack CLI. OFF builds
# everything else (simulator, metrics, MOT I/O, baselines, the scenario and run-config readers)
# and its tests: the sanitizer and fuzzing build (tests/fuzz/README.md) is configured so.
option(LDTRACK_WITH_TORCH "build the LibTorch layer, the scenario runner and the CLI" ON)
# AddressSanitizer + UndefinedBehaviorSanitizer on every target (any UB report aborts the test)
option(LDTRACK_SANITIZE "build with ASan and UBSan" OFF)
if(LDTRACK_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-sanitize-recover=undefined
                      -fno-omit-frame-pointer -g)
  add_link_options(-fsanitize=address,undefined -fno-sanitize-recover=undefined)
endif()
# libFuzzer targets for the input readers (tests/fuzz); needs clang: the libraries get
# coverage instrumentation (-fsanitize=fuzzer-no-link), the targets link libFuzzer's main
option(LDTRACK_BUILD_FUZZERS "build the libFuzzer targets (clang)" OFF)
if(LDTRACK_BUILD_FUZZERS)
  if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
    message(FATAL_ERROR "LDTRACK_BUILD_FUZZERS needs clang (CXX=clang++), got ${CMAKE_CXX_COMPILER_ID}")
  endif()
  add_compile_options(-fsanitize=fuzzer-no-link)
endif()

find_package(Threads REQUIRED)
find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(mujoco REQUIRED)
# Debian's mujoco target lists /usr/include/libqhull_r/, which is not installed
get_target_property(_mujoco_includes mujoco::mujoco INTERFACE_INCLUDE_DIRECTORIES)
list(FILTER _mujoco_includes EXCLUDE REGEX "qhull")
set_target_properties(mujoco::mujoco PROPERTIES INTERFACE_INCLUDE_DIRECTORIES "${_mujoco_includes}")
find_package(PkgConfig REQUIRED)
pkg_check_modules(OSMESA REQUIRED IMPORTED_TARGET osmesa)
pkg_check_modules(TINYXML REQUIRED IMPORTED_TARGET tinyxml)
find_package(urdfdom REQUIRED)
find_package(OpenCV REQUIRED COMPONENTS core imgproc imgcodecs videoio objdetect video calib3d)
find_package(yaml-cpp REQUIRED)
find_package(nlohmann_json 3 REQUIRED)
find_package(CLI11 REQUIRED)
if(LDTRACK_WITH_TORCH)
  find_package(Torch REQUIRED)
endif()

# the project's own source root, so includes read "sim/renderer.h"
set(LDTRACK_SOURCE_ROOT ${CMAKE_CURRENT_SOURCE_DIR})

# ldtrack_add_library(NAME SOURCES... ) : a static library with the project's include root and warnings
function(ldtrack_add_library name)
  add_library(${name} STATIC ${ARGN})
  target_include_directories(${name} PUBLIC ${LDTRACK_SOURCE_ROOT})
  target_compile_options(${name} PRIVATE ${LDTRACK_WARNINGS})
endfunction()

add_subdirectory(common)
add_subdirectory(robot)
add_subdirectory(scenes)
add_subdirectory(sim)
add_subdirectory(motchallenge)
add_subdirectory(metrics)
add_subdirectory(tracker)
add_subdirectory(scenarios)

if(LDTRACK_BUILD_TESTS)
  enable_testing()
  find_package(GTest REQUIRED)
  add_subdirectory(tests)
endif()
if(LDTRACK_BUILD_FUZZERS)
  add_subdirectory(tests/fuzz)
endif()
