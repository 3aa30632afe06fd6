#include "scenario/planner_params_loader.hpp"

#include <cmath>
#include <limits>
#include <string>
#include <vector>

#include "scenario/directed_read.hpp"
#include "scenario/scenario_loader.hpp"

namespace vtt::scenario {

namespace {

using config::ConfigNode;

// Candidate controls are commands, not bounds: any double within the control bounds (read
// inward) is sound. The other planner numbers are tuning (edge duration, goal bias, heading
// weight, time limit): the planner proves its tube with the doubles they become, so they are
// read to nearest.
std::vector<double> candidates(const ConfigNode& node, std::string_view key, double lo, double hi) {
  std::vector<double> values;
  const std::optional<ConfigNode> list = node.find(key);
  if (!list) return values;
  for (const ConfigNode& item : list->elements()) values.push_back(read_within(item, lo, hi));
  if (values.empty()) list->fail("expected at least one value (or leave the key out)");
  return values;
}

}  // namespace

planning::BoxRrtParams planner_params(const ConfigNode& node, const ControlBounds& bounds) {
  node.expect_only({"seed", "max_iterations", "max_time_s", "edge_duration_s", "steps_per_edge",
                    "goal_bias", "speeds", "turn_rates", "heading_weight", "max_edge_attempts",
                    "progress_every", "mode", "enclosure"});
  planning::BoxRrtParams p;
  p.seed = node.optional<std::uint64_t>("seed", p.seed);
  p.max_iterations = node.optional<std::uint64_t>("max_iterations", p.max_iterations);
  if (p.max_iterations == 0) node.at("max_iterations").fail("expected at least 1 iteration");
  if (const std::optional<ConfigNode> t = node.find("max_time_s")) {
    p.max_time_s = t->as_double(config::Infinity::kAllow);
    if (!(p.max_time_s > 0)) t->fail("expected a time > 0 s (or .inf)");
  }
  if (node.has("edge_duration_s")) p.edge_duration_s = node.required_positive("edge_duration_s");
  if (node.has("steps_per_edge"))
    p.steps_per_edge = node.required_in_range<int>("steps_per_edge", 1, 1000);
  if (node.has("goal_bias")) p.goal_bias = node.required_in_range<double>("goal_bias", 0.0, 1.0);
  p.speeds = candidates(node, "speeds", bounds.v_min, bounds.v_max);
  p.turn_rates = candidates(node, "turn_rates", bounds.u_min, bounds.u_max);
  if (node.has("heading_weight")) p.heading_weight = node.required_non_negative("heading_weight");
  if (node.has("max_edge_attempts")) {
    p.max_edge_attempts = node.required_in_range<int>("max_edge_attempts", 1, 1000);
  }
  p.progress_every = node.optional<std::uint64_t>("progress_every", p.progress_every);
  if (const std::optional<ConfigNode> m = node.find("mode")) {
    if (!parse_mode(m->as_string(), p.mode)) {
      m->fail("expected tracking_margin or open_loop, got \"" + m->as_string() + "\"");
    }
  }
  if (const std::optional<ConfigNode> e = node.find("enclosure")) {
    const std::string text = e->as_string();
    if (text == "closed_form") {
      p.enclosure = planning::EdgeEnclosure::kClosedForm;
    } else if (text == "taylor_model") {
      p.enclosure = planning::EdgeEnclosure::kTaylorModel;
    } else {
      e->fail("expected closed_form or taylor_model, got \"" + text + "\"");
    }
  }
  const double max_turn = std::fmax(std::fabs(bounds.u_min), std::fabs(bounds.u_max));
  if (max_turn * p.edge_duration_s / p.steps_per_edge > 2.0) {
    node.fail("|u| edge_duration_s / steps_per_edge must be <= 2 (use more steps per edge)");
  }
  return p;
}

}  // namespace vtt::scenario
