# the ldtrack binary: a thin CLI11 front end over the libraries; one source file per subcommand
add_executable(ldtrack
  main.cpp
  eval_command.cpp
  train_command.cpp
  train_reid_command.cpp
  average_weights_command.cpp
  convert_weights_command.cpp
  run_command.cpp
  regress_command.cpp tune_command.cpp merge_command.cpp
  generate_command.cpp
  preview_command.cpp
  scenario_args.cpp)
target_compile_options(ldtrack PRIVATE ${LDTRACK_WARNINGS})
# the binary lands at build/ldtrack, the path the README uses
set_target_properties(ldtrack PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR})
target_link_libraries(ldtrack PRIVATE ldtrack_common CLI11::CLI11
  ldtrack_metrics
  ldtrack_tracker
  ldtrack_scenarios)
