#pragma once
/// Box-RRT (paper section 1.3; Pepy, Kieffer, Walter, "Reliable robust path planning"): a tree of
/// state boxes grown towards random samples by validated integration under candidate controls.
/// An edge is kept (possibly shortened to its valid prefix) only if the enclosure over EVERY
/// integration step is proved valid by the injected checker; the search succeeds when an end
/// enclosure (hulled with the margin box) lies inside the goal and is itself proved valid, so
/// every tube box, the terminal one included, passed the checker. Before kSolved is reported the
/// whole tube passes check_tube with the same checker. See plan.hpp for what the tube guarantees.
/// With a BoxWorldValidityChecker, a free-space paving first tries to prove that no tube exists
/// (status kUnsolvable; planning/README.md).
#include <Eigen/Core>
#include <functional>
#include <memory>
#include <optional>
#include <vector>

#include "core/planning/box_rrt_params.hpp"
#include "core/planning/edge_propagator.hpp"
#include "core/planning/free_space_paving.hpp"
#include "core/planning/plan.hpp"
#include "core/planning/random.hpp"
#include "core/planning/termination_condition.hpp"
#include "core/planning/validity_checker.hpp"
#include "core/scenario/scenario.hpp"

namespace vtt::planning {

/// The planning query (the checker carries workspace and obstacles).
struct PlanningProblem {
  PlanarBox sampling_region;  ///< where random targets are drawn (the workspace), bounded
  StateBox initial;
  StateBox goal;  ///< theta may be entire; a bounded theta is compared modulo 2 pi
  ControlBounds controls;
  PoseHalfWidths margin;
};

/// The query part of a scenario.
PlanningProblem make_problem(const Scenario& scenario);

class BoxRrt {
 public:
  using ProgressCallback = std::function<void(const PlannerProgress&)>;

  /// Throws std::invalid_argument on misuse: null checker or propagator, steps_per_edge < 1,
  /// edge_duration_s <= 0, goal_bias outside [0, 1], a candidate control outside the bounds,
  /// negative margins.
  BoxRrt(PlanningProblem problem, BoxRrtParams params,
         std::shared_ptr<const StateValidityChecker> checker,
         std::shared_ptr<const EdgePropagator> propagator);

  /// Runs one search from scratch (the RNG is re-seeded with params.seed, so repeated calls give
  /// the same result when the iteration budget ends the search). `progress` is called every
  /// params.progress_every iterations and once at the end.
  PlanResult solve(TerminationCondition termination, const ProgressCallback& progress = {});

  /// The candidate controls in the order they are stored (product of speeds and turn rates).
  const std::vector<Control>& candidates() const { return candidates_; }

 private:
  struct Node {
    Eigen::Vector3d nominal;
    StateBox box;
    int parent = -1;
    double time = 0;
    Control control;                   // of the edge from the parent
    std::vector<StepEnclosure> steps;  // of the edge from the parent
    bool chained = true;
  };
  struct Extension {
    bool added = false;
    std::optional<StateBox> terminal;  // set when the goal was reached by the new node
  };

  std::optional<PlanResult> check_problem() const;
  Eigen::Vector3d sample(Rng& rng) const;
  int nearest(const Eigen::Vector3d& q) const;
  double distance(const Eigen::Vector3d& a, const Eigen::Vector3d& b) const;
  double distance_sq(const Eigen::Vector3d& a, const Eigen::Vector3d& b) const;
  Extension extend(int from, const Eigen::Vector3d& target);
  bool try_edge(int from, Control c, Extension& out);
  StateBox margin_box(const Eigen::Vector3d& nominal) const;
  std::optional<StateBox> goal_terminal(const StateBox& at_end,
                                        const Eigen::Vector3d& nominal) const;
  double distance_to_goal(const Eigen::Vector3d& p) const;
  PlanResult build_result(int goal_node, const StateBox& terminal) const;
  // `solved` if its tube passes check_tube with the injected checker, else kTubeCheckFailed.
  PlanResult checked(PlanResult solved) const;
  // The half-widths every path point keeps clear (planning/README.md); none if not provable.
  std::optional<PlanarGrowth> proof_growth() const;
  // The paving of the checker's world (none without a box world or a growth).
  std::optional<ConnectivityResult> pave() const;
  // True if the segment from the exact end of the edge (enclosed by exact_end) to the child's
  // nominal position, grown by the proof's growth, lies in the child's margin box.
  bool joins_child(const StateBox& exact_end, const Eigen::Vector3d& child_nominal) const;

  PlanningProblem problem_;
  BoxRrtParams params_;
  std::shared_ptr<const StateValidityChecker> checker_;
  std::shared_ptr<const EdgePropagator> propagator_;
  // The checker as a box world (null for other checkers): the world it enforces, for the paving.
  const BoxWorldValidityChecker* world_ = nullptr;
  std::optional<PlanarGrowth> growth_;
  std::vector<Control> candidates_;
  double step_s_;
  std::vector<Node> tree_;
  double best_distance_ = 0;
  std::uint64_t integrations_ = 0;
};

/// The planner for a scenario with the default parts: BoxWorldValidityChecker over the
/// workspace and obstacles, DubinsInclusionPropagator with the scenario's disturbance bounds.
/// `search`: how the checker (and the paving) look up obstacles; kLinear gives the same plan,
/// only slower on many obstacles (for comparisons).
BoxRrt make_box_rrt(const Scenario& scenario, ObstacleSearch search = ObstacleSearch::kGrid);
/// The termination condition of the scenario's planner parameters.
TerminationCondition make_termination(const BoxRrtParams& params);

/// A tube box over `time` with state `state`; its flat part is z = (x, y) and
/// z' = speed (cos theta, sin theta), enclosed over the box (speed: applied speed enclosure).
TubeBox make_tube_box(Interval time, const StateBox& state, Interval speed);

/// True if `box` lies in `goal`, comparing theta modulo 2 pi (sound: the shifted goal theta is
/// an inner enclosure). Used by the planner and the tube checks.
bool inside_goal(const StateBox& box, const StateBox& goal);

}  // namespace vtt::planning
