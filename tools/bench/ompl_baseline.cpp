#include "ompl_baseline.hpp"

#include <ompl/base/goals/GoalRegion.h>
#include <ompl/base/spaces/DubinsStateSpace.h>
#include <ompl/control/ODESolver.h>
#include <ompl/control/SimpleSetup.h>
#include <ompl/control/planners/rrt/RRT.h>
#include <ompl/control/spaces/RealVectorControlSpace.h>
#include <ompl/geometric/SimpleSetup.h>
#include <ompl/geometric/planners/rrt/RRT.h>
#include <ompl/util/Console.h>
#include <ompl/util/RandomNumbers.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cmath>
#include <memory>
#include <vector>

#include "core/planning/obstacle_index.hpp"

namespace vtt::bench {

namespace {

namespace ob = ompl::base;
namespace oc = ompl::control;
namespace og = ompl::geometric;

double box_distance(double v, const Interval& i) {
  return std::fmax(0.0, std::fmax(i.lower() - v, v - i.upper()));
}

// Goal: the (x, y) goal box, any heading. The threshold must be > 0: GoalRegion tests
// distance < threshold, and the distance inside the box is exactly 0 (ompl-facts).
class GoalBox : public ob::GoalRegion {
 public:
  GoalBox(const ob::SpaceInformationPtr& si, const PlanarBox& box) : ob::GoalRegion(si), box_(box) {
    setThreshold(1e-9);
  }
  double distanceGoal(const ob::State* st) const override {
    const auto* s = st->as<ob::SE2StateSpace::StateType>();
    return std::hypot(box_distance(s->getX(), box_(0)), box_distance(s->getY(), box_(1)));
  }

 private:
  PlanarBox box_;
};

struct ChildReport {
  int code = 0;  // 0 solved, 1 approximate, 2 timeout
  double ms = 0;
  double length = 0;
  double check_m = 0;
};

// A point (x, y) at least `margin` inside the workspace and outside every grown obstacle (open
// boxes: the strict test below). search = kGrid: the candidates come from the planner's
// ObstacleIndex over the grown boxes (closed, so every obstacle the strict test can reject is
// among them): the same answers, fewer tests.
ob::StateValidityCheckerFn point_checker(const Scenario& s, double margin,
                                         planning::ObstacleSearch search) {
  std::vector<PlanarBox> grown;
  for (const PlanarBox& o : s.obstacles) {
    PlanarBox g;
    g << Interval(o(0).lower() - margin, o(0).upper() + margin),
        Interval(o(1).lower() - margin, o(1).upper() + margin);
    grown.push_back(g);
  }
  auto index = std::make_shared<const planning::ObstacleIndex>(grown, search);
  return [index, ws = s.workspace, margin](const ob::State* st) {
    const auto* p = st->as<ob::SE2StateSpace::StateType>();
    const double x = p->getX(), y = p->getY();
    if (x < ws(0).lower() + margin || x > ws(0).upper() - margin) return false;
    if (y < ws(1).lower() + margin || y > ws(1).upper() - margin) return false;
    return !index->for_each_candidate(
        Interval(x), Interval(y), [&](const planning::ObstacleIndex::Entry& g) {
          return x > g.x.lower() && x < g.x.upper() && y > g.y.lower() && y < g.y.upper();
        });
  };
}

void set_workspace_bounds(ob::SE2StateSpace& space, const Scenario& s) {
  ob::RealVectorBounds bounds(2);
  bounds.setLow(0, s.workspace(0).lower());
  bounds.setHigh(0, s.workspace(0).upper());
  bounds.setLow(1, s.workspace(1).lower());
  bounds.setHigh(1, s.workspace(1).upper());
  space.setBounds(bounds);
}

template <class Setup>
void set_query(Setup& ss, const ob::StateSpacePtr& space, const Scenario& s, double margin,
               planning::ObstacleSearch search) {
  ss.setStateValidityChecker(point_checker(s, margin, search));
  ob::ScopedState<ob::SE2StateSpace> start(space);
  start->setXY(s.initial(0).mid(), s.initial(1).mid());
  start->setYaw(s.initial(2).mid());
  ss.setStartState(start);
  ss.setGoal(std::make_shared<GoalBox>(ss.getSpaceInformation(), PlanarBox(s.goal.head<2>())));
}

template <class Setup>
ChildReport solve_timed(Setup& ss, double timeout_s) {
  ss.setup();
  const auto t0 = std::chrono::steady_clock::now();
  const ob::PlannerStatus status = ss.solve(timeout_s);
  ChildReport r;
  r.ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
  r.code = status == ob::PlannerStatus::EXACT_SOLUTION         ? 0
           : status == ob::PlannerStatus::APPROXIMATE_SOLUTION ? 1
                                                               : 2;
  return r;
}

ChildReport plan_geometric(const Scenario& s, const OmplQuery& q) {
  auto space = std::make_shared<ob::DubinsStateSpace>(s.controls.v_max / s.controls.u_max);
  set_workspace_bounds(*space, s);
  og::SimpleSetup ss(space);
  set_query(ss, space, s, q.obstacle_margin_m, q.search);
  const ob::SpaceInformationPtr& si = ss.getSpaceInformation();
  if (!std::isnan(q.resolution_m)) {
    si->setStateValidityCheckingResolution(q.resolution_m / space->getMaximumExtent());
  }
  ss.setPlanner(std::make_shared<og::RRT>(si));
  ChildReport r = solve_timed(ss, q.timeout_s);
  r.check_m = si->getStateValidityCheckingResolution() * space->getMaximumExtent();
  if (ss.haveSolutionPath()) r.length = ss.getSolutionPath().length();
  return r;
}

void dubins_ode(const oc::ODESolver::StateType& q, const oc::Control* c,
                oc::ODESolver::StateType& qdot) {
  const double* u = c->as<oc::RealVectorControlSpace::ControlType>()->values;
  qdot.assign(q.size(), 0.0);
  qdot[0] = u[0] * std::cos(q[2]);
  qdot[1] = u[0] * std::sin(q[2]);
  qdot[2] = u[1];
}

ChildReport plan_control(const Scenario& s, const OmplQuery& q) {
  auto space = std::make_shared<ob::SE2StateSpace>();
  set_workspace_bounds(*space, s);
  auto controls = std::make_shared<oc::RealVectorControlSpace>(space, 2);
  ob::RealVectorBounds cb(2);
  cb.setLow(0, s.controls.v_min);
  cb.setHigh(0, s.controls.v_max);
  cb.setLow(1, s.controls.u_min);
  cb.setHigh(1, s.controls.u_max);
  controls->setBounds(cb);
  oc::SimpleSetup ss(controls);
  set_query(ss, space, s, q.obstacle_margin_m, q.search);
  const oc::SpaceInformationPtr& si = ss.getSpaceInformation();
  auto solver = std::make_shared<oc::ODEBasicSolver<>>(si, &dubins_ode);
  // The yaw must stay normalised, or SO2StateSpace::distance asserts (ompl-facts).
  ss.setStatePropagator(oc::ODESolver::getStatePropagator(
      solver, [](const ob::State*, const oc::Control*, double, ob::State* result) {
        ob::SO2StateSpace so2;
        so2.enforceBounds(
            result->as<ob::SE2StateSpace::StateType>()->as<ob::SO2StateSpace::StateType>(1));
      }));
  si->setPropagationStepSize(q.propagation_step_s);
  si->setMinMaxControlDuration(q.min_control_steps, q.max_control_steps);
  ss.setPlanner(std::make_shared<oc::RRT>(si));
  ChildReport r = solve_timed(ss, q.timeout_s);
  r.check_m = q.propagation_step_s * s.controls.v_max;
  if (ss.haveSolutionPath()) r.length = ss.getSolutionPath().asGeometric().length();
  return r;
}

ChildReport plan_in_this_process(const Scenario& s, const OmplQuery& q) {
  ompl::msg::setLogLevel(ompl::msg::LOG_NONE);
  ompl::RNG::setSeed(q.seed);
  const auto plan = [&] {
    return q.planner == OmplPlanner::kControlRrt ? plan_control(s, q) : plan_geometric(s, q);
  };
  // The box-RRT is timed warm (its process ran a warm-up query); a fresh child is not. The
  // warm-up solves the same query first; the timed run's RNGs then draw the next seeds of the
  // same seeded sequence, so it stays reproducible.
  if (q.warm_up) plan();
  return plan();
}

}  // namespace

OmplRun run_ompl(const Scenario& scenario, const OmplQuery& query) {
  int fds[2];
  OmplRun run;
  if (pipe(fds) != 0) {
    run.status = "pipe_failed";
    return run;
  }
  const pid_t pid = fork();
  if (pid == 0) {  // child: plan, report through the pipe, leave without running destructors
    close(fds[0]);
    const ChildReport r = plan_in_this_process(scenario, query);
    const ssize_t written = write(fds[1], &r, sizeof r);
    _exit(written == static_cast<ssize_t>(sizeof r) ? 0 : 3);
  }
  close(fds[1]);
  ChildReport r;
  const ssize_t got = pid > 0 ? read(fds[0], &r, sizeof r) : -1;
  close(fds[0]);
  int wstatus = 0;
  if (pid > 0) waitpid(pid, &wstatus, 0);
  if (pid < 0 || got != static_cast<ssize_t>(sizeof r) || !WIFEXITED(wstatus)) {
    run.status = "aborted";
    return run;
  }
  static const char* const kNames[] = {"solved", "approximate", "timeout"};
  run.status = kNames[r.code];
  run.plan_ms = r.ms;
  run.path_length_m = r.length;
  run.check_spacing_m = r.check_m;
  return run;
}

}  // namespace vtt::bench
