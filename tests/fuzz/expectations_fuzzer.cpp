// libFuzzer target: the regression keys (`expectations:`, `tiers:`) read over the default
// scenario, as `ldtrack regress` reads them from a suite file.
#include <yaml-cpp/yaml.h>

#include "scenarios/scenario/expectation_parse.h"
#include "scenarios/scenario/scenario_loader.h"
#include "tests/fuzz/fuzz_input.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  static const ldt::scenarios::ScenarioSpec kDefault = ldt::scenarios::LoadDefaultScenario();
  return ldt::fuzz::ReadOrRefuse(data, size, [](const std::string& text) {
    YAML::Node root;
    try {
      root = YAML::Load(text);
    } catch (const YAML::Exception&) {
      return;  // not YAML: the scenario loader's own refusal, covered by scenario_fuzzer
    }
    if (!root.IsMap()) return;
    YAML::Node keys(YAML::NodeType::Map);  // a suite file's regression keys; the rest is ignored
    for (const char* key : {"expectations", "tiers"})
      if (root[key]) keys[key] = root[key];
    const ldt::scenarios::YamlFields fields(keys, "fuzz.yaml", "", {"expectations", "tiers"});
    ldt::scenarios::ScenarioSpec spec = kDefault;
    ldt::scenarios::ParseRegressionKeys(fields, &spec);
    for (const auto& tier : spec.tiers) {
      ldt::scenarios::ApplyTier(spec, tier.first);
      ldt::scenarios::TierExpectations(spec, tier.first);
    }
  });
}
