#pragma once
// The default scenario's YAML, embedded at build time from scenarios/suite/default.yaml.
#include <string>

namespace ldt::scenarios {

/// Text of scenarios/suite/default.yaml as it was when the library was built.
const std::string& EmbeddedDefaultScenarioYaml();

}  // namespace ldt::scenarios
