#include "core/planning/box_rrt.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <numeric>
#include <stdexcept>
#include <string>
#include <utility>

#include "core/planning/dubins_inclusion_propagator.hpp"
#include "core/planning/integrator_edge_propagator.hpp"
#include "core/planning/tube_check.hpp"

namespace vtt::planning {

namespace {

constexpr double kPi = 3.14159265358979323846;

// To (-pi, pi]. The nearest-neighbour scan calls this for every node: a loop over the few turns
// a heading accumulates is several times cheaper than std::remainder (BENCHMARKS.md, "Figures
// behind code comments").
double wrap_angle(double a) {
  if (!std::isfinite(a)) return a;
  while (a > kPi) a -= 2.0 * kPi;
  while (a <= -kPi) a += 2.0 * kPi;
  return a;
}

bool bounded(const StateBox& b) {
  return !is_empty(b) && b(0).is_bounded() && b(1).is_bounded() && b(2).is_bounded();
}

std::vector<double> default_speeds(const ControlBounds& c) {
  return {c.v_max, 0.5 * (c.v_min + c.v_max)};
}

std::vector<double> default_turn_rates(const ControlBounds& c) {
  return {c.u_min, 0.5 * c.u_min, 0.0, 0.5 * c.u_max, c.u_max};
}

void require(bool ok, const std::string& what) {
  if (!ok) throw std::invalid_argument("BoxRrt: " + what);
}

std::string milliseconds(double s) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.2f ms", 1e3 * s);
  return buf;
}

// The result when the paving separated start and goal.
PlanResult unsolvable(const ConnectivityResult& c) {
  PlanResult r;
  r.status = PlannerStatus::kUnsolvable;
  r.message = "the goal is not connected to the start (proved by a paving of " +
              std::to_string(c.boxes) + " boxes in " + milliseconds(c.elapsed_s) + ")";
  r.connectivity = c;
  r.elapsed_s = c.elapsed_s;
  return r;
}

// What a timeout adds about the paving: whether the search may just need more iterations.
std::string paving_note(const std::optional<ConnectivityResult>& c) {
  if (!c) return "";
  const std::string boxes = std::to_string(c->boxes) + " boxes";
  if (c->verdict == Connectivity::kJoined) {
    return "; start and goal are joined in the free space grown by the margin (paving of " + boxes +
           "): more iterations may find a tube";
  }
  return "; a paving of " + boxes + " neither separated nor joined start and goal";
}

}  // namespace

bool inside_goal(const StateBox& box, const StateBox& goal) {
  if (is_empty(box) || is_empty(goal)) return false;
  if (!box(0).subset_of(goal(0)) || !box(1).subset_of(goal(1))) return false;
  if (goal(2).is_entire()) return true;
  if (!goal(2).is_bounded() || !box(2).is_bounded()) return box(2).subset_of(goal(2));
  // Shift the goal heading by k 2 pi towards the box; keep only what is surely inside
  // (lower bound rounded up, upper rounded down) so that the test stays sound.
  const double k = std::round((box(2).mid() - goal(2).mid()) / (2.0 * kPi));
  const Interval shift = Interval(k) * Interval::two_pi();
  const Interval lo = Interval(goal(2).lower()) + shift;
  const Interval hi = Interval(goal(2).upper()) + shift;
  return box(2).subset_of(Interval(lo.upper(), hi.lower()));
}

PlanningProblem make_problem(const Scenario& scenario) {
  return {scenario.workspace, scenario.initial, scenario.goal, scenario.controls,
          scenario.tracking_margin};
}

BoxRrt make_box_rrt(const Scenario& scenario, ObstacleSearch search) {
  std::shared_ptr<const EdgePropagator> propagator;
  if (scenario.planner.enclosure == EdgeEnclosure::kTaylorModel) {
    const BoxRrtParams& p = scenario.planner;
    propagator = std::make_shared<IntegratorEdgePropagator>(
        scenario.disturbance, p.edge_duration_s / std::max(p.steps_per_edge, 1));
  } else {
    propagator = std::make_shared<DubinsInclusionPropagator>(scenario.disturbance);
  }
  return BoxRrt(
      make_problem(scenario), scenario.planner,
      std::make_shared<BoxWorldValidityChecker>(scenario.workspace, scenario.obstacles, search),
      std::move(propagator));
}

TerminationCondition make_termination(const BoxRrtParams& params) {
  return TerminationCondition(params.max_iterations, params.max_time_s);
}

BoxRrt::BoxRrt(PlanningProblem problem, BoxRrtParams params,
               std::shared_ptr<const StateValidityChecker> checker,
               std::shared_ptr<const EdgePropagator> propagator)
    : problem_(std::move(problem)),
      params_(std::move(params)),
      checker_(std::move(checker)),
      propagator_(std::move(propagator)),
      step_s_(0) {
  require(checker_ != nullptr, "null validity checker");
  require(propagator_ != nullptr, "null edge propagator");
  require(params_.steps_per_edge >= 1, "steps_per_edge must be >= 1");
  require(params_.edge_duration_s > 0 && std::isfinite(params_.edge_duration_s),
          "edge_duration_s must be finite and > 0");
  require(params_.goal_bias >= 0 && params_.goal_bias <= 1, "goal_bias must be in [0, 1]");
  require(params_.max_edge_attempts >= 1, "max_edge_attempts must be >= 1");
  const PoseHalfWidths& m = problem_.margin;
  require(m.x >= 0 && m.y >= 0 && m.theta >= 0, "tracking margins must be >= 0");
  const ControlBounds& cb = problem_.controls;
  std::vector<double> speeds = params_.speeds.empty() ? default_speeds(cb) : params_.speeds;
  std::vector<double> turns =
      params_.turn_rates.empty() ? default_turn_rates(cb) : params_.turn_rates;
  for (double v : speeds) {
    require(v >= cb.v_min && v <= cb.v_max,
            "candidate speed " + std::to_string(v) + " outside bounds");
  }
  for (double u : turns) {
    require(u >= cb.u_min && u <= cb.u_max,
            "candidate turn rate " + std::to_string(u) + " outside bounds");
  }
  for (double v : speeds) {
    for (double u : turns) candidates_.push_back({v, u});
  }
  // A multiple of 2^-20 s (about 1 us): then every node and box time is a sum of such multiples
  // and exact in doubles, so the tube's time intervals are exactly the integrated ones.
  step_s_ =
      std::ldexp(std::round(std::ldexp(params_.edge_duration_s / params_.steps_per_edge, 20)), -20);
  require(step_s_ > 0, "edge_duration_s / steps_per_edge below 1 us");
  world_ = dynamic_cast<const BoxWorldValidityChecker*>(checker_.get());
  growth_ = proof_growth();
}

// Why the paving proves that no tube exists (planning/README.md has it in full). A tube this
// planner returns holds a polyline from a point of the initial box to a point of the goal whose
// every point p has p +- g inside one of the tube's boxes, each proved inside the workspace and
// clear of the obstacles; so if no such path exists, no tube does. The boxes of an edge enclose
// the flow of its start box B under its command and every admissible disturbance, among them
// none: the exact undisturbed flow from a state of B, translated by any (dx, dy) that keeps the
// state in B, since the Dubins car's flow commutes with translations of (x, y).
// - kTrackingMargin: B = n +- margin around the nominal n, so the polyline runs through the exact
//   undisturbed flow from each n at the step times (each step box holds the segment grown by the
//   margin), then to the child's nominal n'. joins_child proves that last segment, grown by g,
//   inside the child's box n' +- margin: g is 1 - 2^-10 of the margin, and the double n' is far
//   closer than that to the exact end, so joins_child never rejects an edge in practice. A zero
//   margin proves nothing.
// - kOpenLoop: every box encloses the flow of the initial box, so the path is the exact flow
//   from its centre and g is the centre's distance to the box's sides.
std::optional<PlanarGrowth> BoxRrt::proof_growth() const {
  if (world_ == nullptr || !bounded(problem_.initial)) return std::nullopt;
  if (params_.mode == NodeBoxMode::kOpenLoop) {
    const StateBox& b = problem_.initial;
    const Eigen::Vector3d c = mid(b);
    auto inside = [&](int a) {
      return std::min(rounding::sub_down(c(a), b(a).lower()),
                      rounding::sub_down(b(a).upper(), c(a)));
    };
    return PlanarGrowth{std::max(0.0, inside(0)), std::max(0.0, inside(1))};
  }
  constexpr double kShare = 1.0 - 0x1p-10;
  const PlanarGrowth g{rounding::mul_down(problem_.margin.x, kShare),
                       rounding::mul_down(problem_.margin.y, kShare)};
  if (!(g.x > 0) || !(g.y > 0)) return std::nullopt;
  return g;
}

bool BoxRrt::joins_child(const StateBox& exact_end, const Eigen::Vector3d& child_nominal) const {
  if (!growth_ || params_.mode != NodeBoxMode::kTrackingMargin) return true;
  const StateBox child = margin_box(child_nominal);
  const Interval x =
      hull(exact_end(0), Interval(child_nominal(0))) + Interval(-growth_->x, growth_->x);
  const Interval y =
      hull(exact_end(1), Interval(child_nominal(1))) + Interval(-growth_->y, growth_->y);
  return x.subset_of(child(0)) && y.subset_of(child(1));
}

std::optional<ConnectivityResult> BoxRrt::pave() const {
  if (!growth_) return std::nullopt;
  const PlanarBox& w = world_->workspace();
  for (int a = 0; a < 2; ++a) {
    if (!w(a).is_bounded() || !(w(a).width() > 0)) return std::nullopt;
  }
  const ConnectivityQuery q{w, world_->obstacles(), *growth_, problem_.initial.head<2>(),
                            problem_.goal.head<2>()};
  return pave_connectivity(q, {}, world_->search());
}

StateBox BoxRrt::margin_box(const Eigen::Vector3d& n) const {
  const PoseHalfWidths& m = problem_.margin;
  StateBox b;
  b << Interval(n(0)) + Interval(-m.x, m.x), Interval(n(1)) + Interval(-m.y, m.y),
      Interval(n(2)) + Interval(-m.theta, m.theta);
  return b;
}

std::optional<PlanResult> BoxRrt::check_problem() const {
  auto fail = [](PlannerStatus s, std::string why) {
    PlanResult r;
    r.status = s;
    r.message = std::move(why);
    return std::optional<PlanResult>(std::move(r));
  };
  const PlanarBox& s = problem_.sampling_region;
  if (is_empty(s) || !s(0).is_bounded() || !s(1).is_bounded()) {
    return fail(PlannerStatus::kInvalidStart, "sampling region (workspace) is empty or unbounded");
  }
  if (!bounded(problem_.initial))
    return fail(PlannerStatus::kInvalidStart, "initial box is empty or unbounded");
  if (!checker_->is_valid(problem_.initial)) {
    return fail(PlannerStatus::kStartInCollision,
                "initial box is not proved inside the workspace and clear of every obstacle");
  }
  if (params_.mode == NodeBoxMode::kTrackingMargin) {
    const StateBox root = hull(problem_.initial, margin_box(mid(problem_.initial)));
    if (!checker_->is_valid(root)) {
      return fail(PlannerStatus::kInvalidStart,
                  "initial box grown by the tracking margin is not proved clear of obstacles");
    }
  }
  const StateBox& g = problem_.goal;
  if (is_empty(g) || !g(0).is_bounded() || !g(1).is_bounded()) {
    return fail(PlannerStatus::kInvalidGoal, "goal box is empty or unbounded in x or y");
  }
  if (!g(0).intersects(s(0)) || !g(1).intersects(s(1))) {
    return fail(PlannerStatus::kInvalidGoal, "goal box lies outside the workspace");
  }
  const PoseHalfWidths& m = problem_.margin;
  const bool theta_fits = g(2).is_entire() || g(2).width() >= 2 * m.theta;
  if (g(0).width() < 2 * m.x || g(1).width() < 2 * m.y || !theta_fits) {
    return fail(PlannerStatus::kInvalidGoal, "goal box is narrower than the tracking margin box");
  }
  return std::nullopt;
}

double BoxRrt::distance(const Eigen::Vector3d& a, const Eigen::Vector3d& b) const {
  return std::sqrt(distance_sq(a, b));
}

double BoxRrt::distance_sq(const Eigen::Vector3d& a, const Eigen::Vector3d& b) const {
  const double dx = a(0) - b(0), dy = a(1) - b(1);
  const double dth = params_.heading_weight * wrap_angle(a(2) - b(2));
  return dx * dx + dy * dy + dth * dth;
}

double BoxRrt::distance_to_goal(const Eigen::Vector3d& p) const {
  const StateBox& g = problem_.goal;
  const double dx = std::max({0.0, g(0).lower() - p(0), p(0) - g(0).upper()});
  const double dy = std::max({0.0, g(1).lower() - p(1), p(1) - g(1).upper()});
  return std::hypot(dx, dy);
}

Eigen::Vector3d BoxRrt::sample(Rng& rng) const {
  const StateBox& g = problem_.goal;
  const double heading = rng.uniform(-kPi, kPi);
  if (rng.uniform01() < params_.goal_bias) return {g(0).mid(), g(1).mid(), heading};
  const PlanarBox& s = problem_.sampling_region;
  const double x = rng.uniform(s(0).lower(), s(0).upper());
  return {x, rng.uniform(s(1).lower(), s(1).upper()), heading};
}

int BoxRrt::nearest(const Eigen::Vector3d& q) const {
  int best = 0;
  double best_d = std::numeric_limits<double>::infinity();
  for (std::size_t i = 0; i < tree_.size(); ++i) {
    const double d = distance_sq(tree_[i].nominal, q);  // same order as distance(), no sqrt
    if (d < best_d) {
      best_d = d;
      best = static_cast<int>(i);
    }
  }
  return best;
}

std::optional<StateBox> BoxRrt::goal_terminal(const StateBox& at_end,
                                              const Eigen::Vector3d& nominal) const {
  StateBox terminal = at_end;
  if (params_.mode == NodeBoxMode::kTrackingMargin) terminal = hull(at_end, margin_box(nominal));
  if (!inside_goal(terminal, problem_.goal)) return std::nullopt;
  // The terminal box becomes a tube box: proved valid like every other one (the margin box hulled
  // in is not covered by the step enclosures, and the goal may overlap an obstacle).
  if (!checker_->is_valid(terminal)) return std::nullopt;
  return terminal;
}

bool BoxRrt::try_edge(int from, Control c, Extension& out) {
  // Copies: tree_ may reallocate when the child is pushed.
  const StateBox start = tree_[from].box;
  const Eigen::Vector3d n0 = tree_[from].nominal;
  std::vector<StepEnclosure> steps;
  std::optional<StateBox> terminal;
  ++integrations_;
  propagator_->propagate(start, c, step_s_, params_.steps_per_edge, [&](const StepEnclosure& step) {
    if (!checker_->is_valid(step.over_step)) return false;
    steps.push_back(step);
    terminal = goal_terminal(step.at_end, dubins_nominal_flow(n0, c, step.t1));
    return !terminal.has_value();
  });
  if (steps.empty()) return false;
  Node child;
  child.nominal = dubins_nominal_flow(n0, c, steps.back().t1);
  const bool tracked = params_.mode == NodeBoxMode::kTrackingMargin;
  if (tracked && !joins_child(enclose_dubins_flow(n0, c, steps.back().t1), child.nominal)) {
    return false;
  }
  child.box = tracked ? margin_box(child.nominal) : steps.back().at_end;
  // Every node box is an edge's start box (certified states): proved valid, also the last one
  // (which lies in the valid terminal box, so this never rejects a goal edge).
  if (!checker_->is_valid(child.box)) return false;
  child.parent = from;
  child.time = tree_[from].time + steps.back().t1;
  child.control = c;
  child.chained = tree_[from].chained && subset_of(steps.back().at_end, child.box);
  child.steps = std::move(steps);
  best_distance_ = std::min(best_distance_, distance_to_goal(child.nominal));
  tree_.push_back(std::move(child));
  out.added = true;
  out.terminal = terminal;
  return true;
}

BoxRrt::Extension BoxRrt::extend(int from, const Eigen::Vector3d& target) {
  // Rank the candidates by where their undisturbed flow ends: cheap doubles first, then the
  // validated integration only for the most promising few.
  std::vector<std::pair<double, int>> ranked;
  ranked.reserve(candidates_.size());
  for (std::size_t i = 0; i < candidates_.size(); ++i) {
    const Eigen::Vector3d end =
        dubins_nominal_flow(tree_[from].nominal, candidates_[i], params_.edge_duration_s);
    ranked.emplace_back(distance(end, target), static_cast<int>(i));
  }
  std::sort(ranked.begin(), ranked.end());
  Extension out;
  const int attempts = std::min<int>(params_.max_edge_attempts, static_cast<int>(ranked.size()));
  for (int a = 0; a < attempts; ++a) {
    if (try_edge(from, candidates_[ranked[a].second], out)) break;
  }
  return out;
}

PlanResult BoxRrt::solve(TerminationCondition termination, const ProgressCallback& progress) {
  if (std::optional<PlanResult> invalid = check_problem()) return *invalid;
  const std::optional<ConnectivityResult> connectivity = pave();
  if (connectivity && connectivity->verdict == Connectivity::kSeparated) {
    return unsolvable(*connectivity);
  }
  Rng rng(params_.seed);
  tree_.clear();
  integrations_ = 0;
  Node root;
  root.nominal = mid(problem_.initial);
  root.box = problem_.initial;
  if (params_.mode == NodeBoxMode::kTrackingMargin)
    root.box = hull(root.box, margin_box(root.nominal));
  tree_.push_back(root);
  best_distance_ = distance_to_goal(root.nominal);
  PlannerProgress p;
  termination.start();
  std::optional<std::pair<int, StateBox>> solution;
  if (goal_terminal(root.box, root.nominal)) solution.emplace(0, root.box);
  while (!solution && !termination.should_stop(p.iterations)) {
    ++p.iterations;
    const Eigen::Vector3d target = sample(rng);
    const Extension ext = extend(nearest(target), target);
    if (ext.terminal) solution.emplace(static_cast<int>(tree_.size()) - 1, *ext.terminal);
    if (progress && params_.progress_every > 0 && p.iterations % params_.progress_every == 0) {
      p.tree_size = tree_.size();
      p.best_distance_to_goal = best_distance_;
      progress(p);
    }
  }
  p.tree_size = tree_.size();
  p.best_distance_to_goal = solution ? 0.0 : best_distance_;
  // The final report, unless the periodic one just reported this very iteration count.
  const bool just_reported = params_.progress_every > 0 && p.iterations > 0 &&
                             p.iterations % params_.progress_every == 0 && !solution;
  if (progress && !just_reported) progress(p);
  PlanResult result;
  if (solution) {
    result = checked(build_result(solution->first, solution->second));
  } else {
    result.status = PlannerStatus::kTimeout;
    result.message = "no tube within " + std::to_string(p.iterations) + " iterations (" +
                     std::to_string(termination.elapsed_s()) + " s); closest node " +
                     std::to_string(best_distance_) + " m from the goal" +
                     paving_note(connectivity);
  }
  result.connectivity = connectivity;
  result.progress = p;
  result.edges_integrated = integrations_;
  result.elapsed_s = termination.elapsed_s();
  return result;
}

PlanResult BoxRrt::checked(PlanResult solved) const {
  const std::vector<std::string> issues =
      check_tube(solved.tube, *checker_, problem_.initial, problem_.goal);
  if (issues.empty()) return solved;
  PlanResult r;
  r.status = PlannerStatus::kTubeCheckFailed;
  r.message = "the tube failed its final check (" + issues.front() +
              "): the edge propagator or the validity checker breaks its contract";
  return r;
}

PlanResult BoxRrt::build_result(int goal_node, const StateBox& terminal) const {
  std::vector<int> path;
  for (int n = goal_node; n > 0; n = tree_[n].parent) path.push_back(n);
  std::reverse(path.begin(), path.end());
  PlanResult r;
  r.status = PlannerStatus::kSolved;
  for (int n : path) {
    const Node& node = tree_[n];
    const Node& parent = tree_[node.parent];
    PlanEdge e;
    e.command = node.control;
    e.t_start = parent.time;
    e.step_s = step_s_;
    e.nominal_start = parent.nominal;
    e.start_box = parent.box;
    e.first_box = static_cast<int>(r.tube.boxes.size());
    e.box_count = static_cast<int>(node.steps.size());
    e.chained = parent.chained;
    const Interval speed = propagator_->applied_speed(node.control);
    for (const StepEnclosure& s : node.steps) {
      r.tube.boxes.push_back(
          make_tube_box(Interval(parent.time + s.t0, parent.time + s.t1), s.over_step, speed));
    }
    r.edges.push_back(e);
  }
  const Node& last = tree_[goal_node];
  const Interval speed = path.empty() ? Interval(0.0) : propagator_->applied_speed(last.control);
  r.tube.boxes.push_back(make_tube_box(Interval(last.time), terminal, speed));
  return r;
}

TubeBox make_tube_box(Interval time, const StateBox& state, Interval speed) {
  TubeBox b;
  b.time = time;
  b.state = state;
  b.flat << state(0), state(1), speed * cos(state(2)), speed * sin(state(2));
  return b;
}

}  // namespace vtt::planning
