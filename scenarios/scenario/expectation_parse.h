#pragma once
// Reads the `expectations:` and `tiers:` keys of a scenario file (format: expectation_spec.h)
// with the project's checked YAML reading: errors name file, line, key path and reason.
#include <string>

#include "scenarios/scenario/expectation_spec.h"
#include "scenarios/scenario/scenario_spec.h"
#include "scenarios/scenario/yaml_fields.h"

namespace ldt::scenarios {

/// Tracker names an expectation may name.
std::vector<std::string> ExpectationTrackerNames();

/// Parses "<op> <number>" (e.g. ">= 0.55") for `metric`; `fields`/`key` locate errors.
MetricExpectation ParseThreshold(const YamlFields& fields, const std::string& key);

/// Fills spec->expectations and spec->tiers from the document root `root` (after the cameras
/// are known: tier cameras are checked against the robot's). Throws ldt::InputError.
void ParseRegressionKeys(const YamlFields& root, ScenarioSpec* spec);

/// The scenario reduced to tier `tier` ("full": unchanged): frames, cameras, camera resolution
/// (intrinsics recomputed). Throws ldt::InputError when the scenario has no such tier.
ScenarioSpec ApplyTier(const ScenarioSpec& spec, const std::string& tier);

/// The expectations of tier `tier` ("full": the top-level ones; empty when none).
const std::vector<TrackerExpectation>& TierExpectations(const ScenarioSpec& spec,
                                                        const std::string& tier);

}  // namespace ldt::scenarios
