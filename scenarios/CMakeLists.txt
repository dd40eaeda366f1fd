# scenarios/: scenario files and loader, runner, reports, and the ldtrack CLI.

# the default scenario is embedded, so `ldtrack generate` works from any directory
set(LDTRACK_DEFAULT_SCENARIO_FILE ${CMAKE_CURRENT_SOURCE_DIR}/suite/default.yaml)
file(READ ${LDTRACK_DEFAULT_SCENARIO_FILE} LDTRACK_DEFAULT_SCENARIO_TEXT)
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${LDTRACK_DEFAULT_SCENARIO_FILE})
configure_file(scenario/default_scenario.cpp.in ${CMAKE_CURRENT_BINARY_DIR}/default_scenario.cpp @ONLY)

# ldtrack_scenario_files: the readers of a user's YAML (scenario files with their expectations and
# tiers, run config files); no LibTorch, so the sanitizer and fuzzing build has them.
ldtrack_add_library(ldtrack_scenario_files
  scenario/yaml_fields.cpp
  scenario/scenario_loader.cpp
  scenario/expectation_parse.cpp
  run/run_config.cpp
  ${CMAKE_CURRENT_BINARY_DIR}/default_scenario.cpp)
target_link_libraries(ldtrack_scenario_files PUBLIC ldtrack_sim ldtrack_robot ldtrack_scenes
  ldtrack_baselines ldtrack_tracker_config ldtrack_common yaml-cpp)

if(NOT LDTRACK_WITH_TORCH)
  return()
endif()

ldtrack_add_library(ldtrack_scenarios
  scenario/scenario_world.cpp
  generate/generate_dataset.cpp
  preview/contact_sheet.cpp
  run/frame_source.cpp
  run/frame_detector.cpp
  run/overlay_video.cpp
  run/run_report.cpp
  run/run_tracking.cpp
  regress/regress.cpp regress/junit.cpp shard/shard.cpp
  tune/grid.cpp tune/tune_cache.cpp tune/tune_run.cpp tune/tune_outputs.cpp tune/merge.cpp tune/occlusion_study.cpp)
target_link_libraries(ldtrack_scenarios PUBLIC ldtrack_scenario_files ldtrack_sim ldtrack_robot ldtrack_scenes
  ldtrack_common yaml-cpp nlohmann_json::nlohmann_json)
target_link_libraries(ldtrack_scenarios PUBLIC ldtrack_tracker ldtrack_metrics ldtrack_line_chart)
add_subdirectory(cli)
