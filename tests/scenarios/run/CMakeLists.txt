# `ldtrack run` end to end through the binary (its config file reader: ../CMakeLists.txt)
ldtrack_add_test(scenarios_run_test MUJOCO SOURCES run_command_test.cpp public_detections_test.cpp
  LIBS ldtrack_scenarios nlohmann_json::nlohmann_json)
target_compile_definitions(scenarios_run_test PRIVATE LDTRACK_BINARY="$<TARGET_FILE:ldtrack>")
add_dependencies(scenarios_run_test ldtrack)
