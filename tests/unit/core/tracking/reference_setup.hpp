#pragma once
// The reference scenario (config/scenarios/reference.yaml, read from the source tree) and its
// tube, planned once per test process with the scenario's own planner settings (iteration
// bounded: same seed, same tube).
#include <gtest/gtest.h>

#include <string>

#include "core/planning/box_rrt.hpp"
#include "core/tracking/scenario_settings.hpp"
#include "scenario/scenario_loader.hpp"

namespace vtt::test {

struct ReferenceSetup {
  Scenario scenario;
  planning::PlanResult plan;
};

inline const ReferenceSetup& reference_setup() {
  static const ReferenceSetup setup = [] {
    ReferenceSetup s;
    s.scenario =
        scenario::load_scenario(std::string(VTT_SOURCE_DIR) + "/config/scenarios/reference.yaml");
    planning::BoxRrt planner = planning::make_box_rrt(s.scenario);
    s.plan = planner.solve(planning::make_termination(s.scenario.planner));
    return s;
  }();
  return setup;
}

}  // namespace vtt::test
