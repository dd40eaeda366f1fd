// libFuzzer target: the scenario YAML loader (scene, robot, people, lighting, expectations, tiers),
// with every tier the file declares applied.
#include "scenarios/scenario/expectation_parse.h"
#include "scenarios/scenario/scenario_loader.h"
#include "tests/fuzz/fuzz_input.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  return ldt::fuzz::ReadOrRefuse(data, size, [](const std::string& text) {
    const ldt::scenarios::ScenarioSpec spec =
        ldt::scenarios::ParseScenario(text, "fuzz.yaml", LDTRACK_SOURCE_DIR "/scenarios/suite");
    for (const auto& tier : spec.tiers) ldt::scenarios::ApplyTier(spec, tier.first);
  });
}
