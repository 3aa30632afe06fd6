#pragma once
/// The planner process's logic: plan the scenario with the box-RRT (progress on `out`), check
/// the tube independently (check_tube), save it, publish tube, rviz scene and status, then stay
/// alive so that late joiners get the transient-local tube. With goal_source topic it plans for
/// each goal from the GoalInbox instead, from the robot's latest pose enclosure.
#include <atomic>
#include <cstdint>
#include <iosfwd>
#include <string>

#include "core/planning/plan.hpp"
#include "core/scenario/scenario.hpp"
#include "planner/goal_inbox.hpp"
#include "planner/plan_publisher.hpp"
#include "planner/planner_settings.hpp"

namespace vtt::planner_node {

/// Exit statuses of run(): a tube was published (and shutdown was requested or exit_after_s
/// passed), or no tube (any non-solved planner status, or a tube that failed its check).
inline constexpr int kExitTube = 0;
inline constexpr int kExitNoTube = 1;

class PlannerNode {
 public:
  /// `publisher` may be null (dry run: nothing is published). The settings' seed, max_time_s
  /// and max_iterations override the scenario's planner parameters.
  PlannerNode(PlannerSettings settings, Scenario scenario, std::string node_name,
              PlanPublisher* publisher, GoalInbox* inbox = nullptr);

  /// Plans once, then checks, saves and publishes; returns the result (status kSolved only if
  /// the tube also passed check_tube). Messages go to `out`, problems to `err`.
  const planning::PlanResult& plan(std::ostream& out, std::ostream& err);

  /// plan(), then (solved, not a dry run) republishes the status every status_period_s until
  /// `stop` or exit_after_s. Returns kExitTube or kExitNoTube. With goal_source topic (and an
  /// inbox): serve() instead.
  int run(const std::atomic<bool>& stop, std::ostream& out, std::ostream& err);

  /// Until `stop`: for each goal from the inbox, the goal box (goal_request.hpp) or a refusal
  /// (logged, status "goal refused": nothing is published, nothing moves), then a plan from the
  /// robot's latest pose enclosure (start_from_enclosure; the scenario's start before the first
  /// pose), checked and published as plan() does. A failed plan is reported and the node waits
  /// for the next goal. Returns kExitTube.
  int serve(const std::atomic<bool>& stop, std::ostream& out, std::ostream& err);

  /// map_source topic: the map's workspace and obstacle boxes (core/map) replace the scenario's;
  /// false (the reason on `err`, the old ones kept) for a map the planner cannot use (rotated).
  bool apply_map(const msg::OccupancyGrid& map, std::ostream& out, std::ostream& err);

  /// Plans `problem` (the scenario with another start and goal) as plan() does.
  const planning::PlanResult& plan_problem(const Scenario& problem, std::ostream& out,
                                           std::ostream& err);

  const Scenario& scenario() const { return scenario_; }
  const planning::PlanResult& result() const { return result_; }
  double plan_ms() const { return plan_ms_; }

 private:
  void publish_status(const std::string& state, const planning::PlannerProgress& progress);
  bool check(const Scenario& problem, std::ostream& err);
  void report_failure(std::ostream& err);

  PlannerSettings settings_;
  Scenario scenario_;
  std::string node_name_;
  PlanPublisher* publisher_;
  GoalInbox* inbox_;
  bool have_map_ = false;
  planning::PlanResult result_;
  double plan_ms_ = 0;
};

}  // namespace vtt::planner_node
