# libFuzzer targets for the readers of user input (configure with -DLDTRACK_BUILD_FUZZERS=ON and
# clang; tests/fuzz/README.md). run_fuzzers.sh runs them on the seed corpus.
# ldtrack_add_fuzzer(NAME LIBS lib...) : NAME_fuzzer from NAME_fuzzer.cpp, linked with libFuzzer
function(ldtrack_add_fuzzer name)
  cmake_parse_arguments(F "" "" "LIBS" ${ARGN})
  add_executable(${name}_fuzzer ${name}_fuzzer.cpp)
  target_compile_options(${name}_fuzzer PRIVATE ${LDTRACK_WARNINGS})
  target_compile_definitions(${name}_fuzzer PRIVATE LDTRACK_SOURCE_DIR="${LDTRACK_SOURCE_ROOT}")
  target_link_libraries(${name}_fuzzer PRIVATE ${F_LIBS})
  target_link_options(${name}_fuzzer PRIVATE -fsanitize=fuzzer)
endfunction()

ldtrack_add_fuzzer(mot_text LIBS ldtrack_motchallenge)
ldtrack_add_fuzzer(seqinfo LIBS ldtrack_motchallenge)
ldtrack_add_fuzzer(scenario LIBS ldtrack_scenario_files)
ldtrack_add_fuzzer(run_config LIBS ldtrack_scenario_files)
ldtrack_add_fuzzer(expectations LIBS ldtrack_scenario_files)
ldtrack_add_fuzzer(urdf LIBS ldtrack_robot)
