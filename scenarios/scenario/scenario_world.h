#pragma once
// Turns a validated ScenarioSpec into a running Simulation: scene, robot, people (appearances from
// the seed), crowd model and lighting.
#include <memory>

#include "scenarios/scenario/scenario_spec.h"
#include "sim/simulation.h"

namespace ldt::scenarios {

/// The people of a scenario with appearances drawn from its seed (ids 1..N in group order;
/// groups with `clothing: similar` share near-identical clothes).
std::vector<sim::PersonSpec> PeopleFor(const ScenarioSpec& spec);

/// The world document inputs of a scenario.
sim::WorldSpec WorldSpecFor(const ScenarioSpec& spec);

/// A fresh simulation of the scenario at frame 1.
std::unique_ptr<sim::Simulation> MakeSimulation(const ScenarioSpec& spec);

}  // namespace ldt::scenarios
