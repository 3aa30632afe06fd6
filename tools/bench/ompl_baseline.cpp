#include "ompl_baseline.hpp"

#include <ompl/base/goals/GoalRegion.h>
#include <ompl/base/spaces/DubinsStateSpace.h>
#include <ompl/geometric/SimpleSetup.h>
#include <ompl/geometric/planners/rrt/RRT.h>
#include <ompl/util/Console.h>
#include <ompl/util/RandomNumbers.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cmath>
#include <cstring>
#include <limits>
#include <memory>

namespace vtt::bench {

namespace {

namespace ob = ompl::base;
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
};

ChildReport plan_in_this_process(const Scenario& s, std::uint64_t seed, double timeout_s,
                                 double margin, double resolution_m) {
  ompl::msg::setLogLevel(ompl::msg::LOG_NONE);
  ompl::RNG::setSeed(seed);
  auto space = std::make_shared<ob::DubinsStateSpace>(s.controls.v_max / s.controls.u_max);
  ob::RealVectorBounds bounds(2);
  bounds.setLow(0, s.workspace(0).lower());
  bounds.setHigh(0, s.workspace(0).upper());
  bounds.setLow(1, s.workspace(1).lower());
  bounds.setHigh(1, s.workspace(1).upper());
  space->setBounds(bounds);
  og::SimpleSetup ss(space);
  const std::vector<PlanarBox> obstacles = s.obstacles;
  const PlanarBox ws = s.workspace;
  ss.setStateValidityChecker([obstacles, ws, margin](const ob::State* st) {
    const auto* p = st->as<ob::SE2StateSpace::StateType>();
    const double x = p->getX(), y = p->getY();
    if (x < ws(0).lower() + margin || x > ws(0).upper() - margin) return false;
    if (y < ws(1).lower() + margin || y > ws(1).upper() - margin) return false;
    for (const PlanarBox& o : obstacles) {
      if (x > o(0).lower() - margin && x < o(0).upper() + margin && y > o(1).lower() - margin &&
          y < o(1).upper() + margin) {
        return false;
      }
    }
    return true;
  });
  ss.getSpaceInformation()->setStateValidityCheckingResolution(resolution_m /
                                                               space->getMaximumExtent());
  ob::ScopedState<ob::SE2StateSpace> start(space);
  start->setXY(s.initial(0).mid(), s.initial(1).mid());
  start->setYaw(s.initial(2).mid());
  ss.setStartState(start);
  ss.setGoal(std::make_shared<GoalBox>(ss.getSpaceInformation(), PlanarBox(s.goal.head<2>())));
  ss.setPlanner(std::make_shared<og::RRT>(ss.getSpaceInformation()));
  ss.setup();
  const auto t0 = std::chrono::steady_clock::now();
  const ob::PlannerStatus status = ss.solve(timeout_s);
  ChildReport r;
  r.ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
  r.code = status == ob::PlannerStatus::EXACT_SOLUTION         ? 0
           : status == ob::PlannerStatus::APPROXIMATE_SOLUTION ? 1
                                                               : 2;
  if (ss.haveSolutionPath()) r.length = ss.getSolutionPath().length();
  return r;
}

}  // namespace

OmplRun run_ompl_rrt(const Scenario& scenario, std::uint64_t seed, double timeout_s,
                     double obstacle_margin_m, double resolution_m) {
  int fds[2];
  OmplRun run;
  run.plan_ms = std::numeric_limits<double>::quiet_NaN();
  if (pipe(fds) != 0) {
    run.status = "pipe_failed";
    return run;
  }
  const pid_t pid = fork();
  if (pid == 0) {  // child: plan, report through the pipe, leave without running destructors
    close(fds[0]);
    const ChildReport r =
        plan_in_this_process(scenario, seed, timeout_s, obstacle_margin_m, resolution_m);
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
  return run;
}

}  // namespace vtt::bench
