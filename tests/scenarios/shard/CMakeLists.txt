ldtrack_add_test(scenarios_shard_test MUJOCO SOURCES shard_test.cpp LIBS ldtrack_scenarios)
# `ldtrack generate --seed-set --shard` end to end through the binary
ldtrack_add_test(scenarios_generate_shard_cli_test MUJOCO SOURCES generate_shard_cli_test.cpp LIBS ldtrack_scenarios)
target_compile_definitions(scenarios_generate_shard_cli_test PRIVATE LDTRACK_BINARY="$<TARGET_FILE:ldtrack>")
add_dependencies(scenarios_generate_shard_cli_test ldtrack)
