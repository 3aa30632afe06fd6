#include "planner/planner_node.hpp"

#include <chrono>
#include <optional>
#include <ostream>
#include <stdexcept>
#include <string>
#include <thread>
#include <utility>

#include "core/map/grid_boxes.hpp"
#include "core/planning/box_rrt.hpp"
#include "core/planning/tube_check.hpp"
#include "node/map_message.hpp"
#include "node/tube_message.hpp"
#include "node/wire_time.hpp"
#include "planner/goal_request.hpp"
#include "planner/plan_messages.hpp"
#include "scenario/tube_file.hpp"

namespace vtt::planner_node {

PlannerNode::PlannerNode(PlannerSettings settings, Scenario scenario, std::string node_name,
                         PlanPublisher* publisher, GoalInbox* inbox)
    : settings_(std::move(settings)),
      scenario_(std::move(scenario)),
      node_name_(std::move(node_name)),
      publisher_(publisher),
      inbox_(inbox) {
  if (settings_.seed) scenario_.planner.seed = *settings_.seed;
  if (settings_.max_time_s) scenario_.planner.max_time_s = *settings_.max_time_s;
  if (settings_.max_iterations) scenario_.planner.max_iterations = *settings_.max_iterations;
}

void PlannerNode::publish_status(const std::string& state,
                                 const planning::PlannerProgress& progress) {
  if (publisher_ == nullptr) return;
  publisher_->publish_status(status_message(node_name_, state, progress, result_.tube.boxes.size(),
                                            result_.tube.plan_id, plan_ms_, result_.message,
                                            node::time_from_ns(node::wall_clock_ns())));
}

bool PlannerNode::check(const Scenario& problem, std::ostream& err) {
  const planning::BoxWorldValidityChecker checker(problem.workspace, problem.obstacles);
  const std::vector<std::string> issues =
      planning::check_tube(result_.tube, checker, problem.initial, problem.goal);
  if (issues.empty()) return true;
  for (const std::string& issue : issues) err << "planner: tube check failed: " << issue << '\n';
  result_.status = planning::PlannerStatus::kTimeout;  // not a usable tube: never publish it
  result_.message = "the tube failed its independent check (" + issues.front() + ")";
  return false;
}

void PlannerNode::report_failure(std::ostream& err) {
  err << "planner: no tube: " << planning::to_string(result_.status) << ": " << result_.message
      << '\n';
  publish_status(std::string(planning::to_string(result_.status)), result_.progress);
}

const planning::PlanResult& PlannerNode::plan(std::ostream& out, std::ostream& err) {
  return plan_problem(scenario_, out, err);
}

const planning::PlanResult& PlannerNode::plan_problem(const Scenario& problem, std::ostream& out,
                                                      std::ostream& err) {
  const msg::Time start_stamp = node::time_from_ns(node::wall_clock_ns());
  if (publisher_ != nullptr) {
    publisher_->publish_markers(scene_markers(problem, Tube{}, start_stamp, settings_.frame_id));
  }
  out << "planner: scenario '" << problem.name << "', seed " << problem.planner.seed << ", at most "
      << problem.planner.max_iterations << " iterations / " << problem.planner.max_time_s << " s\n";
  planning::BoxRrt planner = planning::make_box_rrt(problem);
  const auto t0 = std::chrono::steady_clock::now();
  result_ = planner.solve(
      planning::make_termination(problem.planner), [&](const planning::PlannerProgress& p) {
        out << "planner: " << p.iterations << " iterations, tree " << p.tree_size << " nodes, best "
            << p.best_distance_to_goal << " m from the goal\n";
        publish_status("planning", p);
      });
  plan_ms_ =
      std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
  if (result_.status != planning::PlannerStatus::kSolved || !check(problem, err)) {
    report_failure(err);
    return result_;
  }
  const msg::Time stamp = node::time_from_ns(node::wall_clock_ns());
  result_.tube.plan_id = (static_cast<std::uint64_t>(stamp.sec) << 32) | stamp.nanosec;
  out << "planner: solved in " << plan_ms_ << " ms: " << result_.tube.boxes.size() << " boxes over "
      << result_.tube.boxes.back().time.upper() << " s, " << result_.edges.size()
      << " edges, plan_id " << result_.tube.plan_id << '\n';
  if (!settings_.save_tube.empty()) {
    scenario::write_tube_file(settings_.save_tube, scenario::make_tube_file(problem, result_));
    out << "planner: tube written to " << settings_.save_tube << '\n';
  }
  if (publisher_ != nullptr) {
    publisher_->publish_tube(node::tube_message(problem, result_.tube, stamp, settings_.frame_id));
    publisher_->publish_markers(scene_markers(problem, result_.tube, stamp, settings_.frame_id));
    publish_status("solved", result_.progress);
  }
  return result_;
}

bool PlannerNode::apply_map(const msg::OccupancyGrid& map, std::ostream& out, std::ostream& err) {
  try {
    const map::MapBoxes boxes = map::map_boxes(node::grid_from_message(map));
    scenario_.workspace = boxes.workspace;
    scenario_.obstacles = boxes.obstacles;
  } catch (const std::invalid_argument& e) {
    err << "planner: map refused: " << e.what() << '\n';
    result_.message = std::string("map refused: ") + e.what();
    return false;
  }
  have_map_ = true;
  out << "planner: map " << map.info.width << " x " << map.info.height << " cells of "
      << map.info.resolution << " m: " << scenario_.obstacles.size() << " obstacle boxes\n";
  if (publisher_ != nullptr) {
    publisher_->publish_markers(scene_markers(
        scenario_, Tube{}, node::time_from_ns(node::wall_clock_ns()), settings_.frame_id));
  }
  return true;
}

int PlannerNode::run(const std::atomic<bool>& stop, std::ostream& out, std::ostream& err) {
  if (settings_.goal_source == PlannerSettings::GoalSource::kTopic && inbox_ != nullptr) {
    return serve(stop, out, err);
  }
  if (settings_.map_source == PlannerSettings::MapSource::kTopic && inbox_ != nullptr) {
    out << "planner: waiting for a map on /map\n";
    while (!have_map_ && !stop.load()) {
      if (std::optional<msg::OccupancyGrid> m = inbox_->take_map()) apply_map(*m, out, err);
      std::this_thread::sleep_for(std::chrono::milliseconds(10));
    }
    if (!have_map_) return kExitNoTube;
  }
  plan(out, err);
  const bool solved = result_.status == planning::PlannerStatus::kSolved;
  if (publisher_ == nullptr) return solved ? kExitTube : kExitNoTube;
  using Clock = std::chrono::steady_clock;
  const auto start = Clock::now();
  // A failed plan stays up briefly so that status readers get the error; a tube stays up until
  // shutdown (transient local: the writer must be alive for late joiners) or exit_after_s.
  const double linger_s = solved ? settings_.exit_after_s : 0.5;
  auto next_status = start;
  while (!stop.load()) {
    const auto now = Clock::now();
    if (linger_s > 0 && now - start >= std::chrono::duration<double>(linger_s)) break;
    if (now >= next_status) {
      publish_status(solved ? "solved" : std::string(planning::to_string(result_.status)),
                     result_.progress);
      next_status = now + std::chrono::duration_cast<Clock::duration>(
                              std::chrono::duration<double>(settings_.status_period_s));
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  }
  if (solved) out << "planner: shutting down\n";
  return solved ? kExitTube : kExitNoTube;
}

}  // namespace vtt::planner_node

namespace vtt::planner_node {

int PlannerNode::serve(const std::atomic<bool>& stop, std::ostream& out, std::ostream& err) {
  using Clock = std::chrono::steady_clock;
  const GoalSettings goal_settings{settings_.frame_id, settings_.goal_tolerance_m,
                                   settings_.goal_heading_tolerance_rad};
  const auto stamp = [] { return node::time_from_ns(node::wall_clock_ns()); };
  if (publisher_ != nullptr) {
    publisher_->publish_markers(scene_markers(scenario_, Tube{}, stamp(), settings_.frame_id));
  }
  out << "planner: scenario '" << scenario_.name << "': waiting for goals on /goal_pose\n";
  std::string state = "waiting for a goal";
  auto next_status = Clock::now();
  const bool needs_map = settings_.map_source == PlannerSettings::MapSource::kTopic;
  while (!stop.load()) {
    if (needs_map) {
      if (std::optional<msg::OccupancyGrid> m = inbox_->take_map()) {
        if (!apply_map(*m, out, err)) state = "map refused";
      }
    }
    if (std::optional<msg::PoseStamped> goal_pose = inbox_->take_goal()) {
      const GoalDecision decision =
          needs_map && !have_map_
              ? GoalDecision{std::nullopt, "no map yet (map_source: topic, nothing on /map)"}
              : goal_from_pose(*goal_pose, scenario_, goal_settings);
      if (!decision.goal) {
        err << "planner: goal refused: " << decision.refusal << '\n';
        result_.message = decision.refusal;
        state = "goal refused";
      } else {
        Scenario problem = scenario_;
        problem.goal = *decision.goal;
        if (const std::optional<msg::StateEnclosure> pose = inbox_->latest_pose()) {
          problem.initial = start_from_enclosure(*pose);
        }
        out << "planner: goal (" << goal_pose->pose.position.x << ", " << goal_pose->pose.position.y
            << ") received\n";
        plan_problem(problem, out, err);
        state = result_.status == planning::PlannerStatus::kSolved
                    ? "solved"
                    : std::string(planning::to_string(result_.status));
      }
      next_status = Clock::now();
    }
    if (Clock::now() >= next_status) {
      publish_status(state, result_.progress);
      next_status = Clock::now() + std::chrono::duration_cast<Clock::duration>(
                                       std::chrono::duration<double>(settings_.status_period_s));
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
  }
  out << "planner: shutting down\n";
  return kExitTube;
}

}  // namespace vtt::planner_node
