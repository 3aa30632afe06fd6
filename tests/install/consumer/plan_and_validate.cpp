// An outside project's use of an installed vtt (tests/install): plans a tube with the box-RRT on
// a scenario file, then asks the tracker's validator about two commands from the start box: the
// plan's own first command over its first edge (accepted) and the hardest turn the other way
// (refused).
//   plan_and_validate SCENARIO.yaml
// Exit status 0 only if the plan is solved and both verdicts are as expected.
#include <exception>
#include <iostream>
#include <span>
#include <string>

#include "core/planning/box_rrt.hpp"
#include "core/tracking/command_validator.hpp"
#include "scenario/scenario_loader.hpp"

namespace {

using vtt::planning::Control;
using vtt::tracking::CommandValidator;

/// The validator's verdict on `command` held for `duration_s` from `start`, printed.
bool accepted(CommandValidator& validator, const vtt::StateBox& start, Control command,
              double duration_s, std::span<const vtt::TubeBox> tube, const std::string& what) {
  vtt::tracking::SegmentCheck check;
  validator.check(
      start,
      vtt::tracking::Segment::command(vtt::Interval(command.v), vtt::Interval(command.u),
                                      vtt::Interval(duration_s)),
      tube, check);
  std::cout << what << " (v " << command.v << " m/s, u " << command.u << " rad/s for " << duration_s
            << " s): " << (check.ok ? "accepted" : "refused, " + check.reason) << "\n";
  return check.ok;
}

int run(const std::string& scenario_file) {
  const vtt::Scenario scenario = vtt::scenario::load_scenario(scenario_file);
  vtt::planning::BoxRrt planner = vtt::planning::make_box_rrt(scenario);
  const vtt::planning::PlanResult plan =
      planner.solve(vtt::planning::make_termination(scenario.planner));
  std::cout << "plan: " << vtt::planning::to_string(plan.status) << ", " << plan.tube.boxes.size()
            << " tube boxes, " << plan.edges.size() << " edges\n";
  if (plan.status != vtt::planning::PlannerStatus::kSolved || plan.edges.empty()) {
    return 1;
  }

  vtt::tracking::ValidatorSettings settings;
  settings.disturbance = scenario.disturbance;
  CommandValidator validator(settings);
  const vtt::planning::PlanEdge& first = plan.edges.front();
  const double edge_s = first.step_s * first.box_count;
  const bool planned = accepted(validator, scenario.initial, first.command, edge_s, plan.tube.boxes,
                                "planned command");
  // Full speed and the hardest turn the other way, as long: the heading ends about 2 rad away
  // from the plan's, outside every tube box.
  const double other_way = first.command.u >= 0 ? scenario.controls.u_min : scenario.controls.u_max;
  const bool turned = accepted(validator, scenario.initial, {scenario.controls.v_max, other_way},
                               edge_s, plan.tube.boxes, "opposite turn");
  const bool as_expected = planned && !turned;
  std::cout << (as_expected ? "verdicts as expected" : "UNEXPECTED verdicts") << "\n";
  return as_expected ? 0 : 1;
}

}  // namespace

int main(int argc, char** argv) {
  if (argc != 2) {
    std::cerr << "usage: plan_and_validate SCENARIO.yaml\n";
    return 2;
  }
  try {
    return run(argv[1]);
  } catch (const std::exception& e) {
    std::cerr << "plan_and_validate: " << e.what() << "\n";
    return 1;
  }
}
