ldtrack_add_test(scenarios_regress_test MUJOCO SOURCES regress_test.cpp LIBS ldtrack_scenarios)
# the CI tier: `ldtrack regress --tier short` on the suite (expectations in scenarios/suite/*.yaml)
add_test(NAME scenarios_regress_short_tier
  COMMAND ldtrack regress --suite ${LDTRACK_SOURCE_ROOT}/scenarios/suite --tier short -q
          --junit ${CMAKE_CURRENT_BINARY_DIR}/regress_short/junit.xml -o ${CMAKE_CURRENT_BINARY_DIR}/regress_short)
set_tests_properties(scenarios_regress_short_tier PROPERTIES LABELS "regression" TIMEOUT 1200)
