# `ldtrack run` end to end through the binary, and its config file reader
ldtrack_add_test(scenarios_run_test SOURCES run_command_test.cpp run_config_test.cpp public_detections_test.cpp
  LIBS ldtrack_scenarios nlohmann_json::nlohmann_json)
target_compile_definitions(scenarios_run_test PRIVATE LDTRACK_BINARY="$<TARGET_FILE:ldtrack>")
add_dependencies(scenarios_run_test ldtrack)
