#include "rogue_cases.hpp"

#include <algorithm>
#include <limits>
#include <sstream>

#include "../plant/plant_peer.hpp"

namespace vtt::rogue::testing {

namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
constexpr double kInf = std::numeric_limits<double>::infinity();

/// As the components print an interval: every digit a double needs.
std::string show(const msg::Interval& i) {
  std::ostringstream os;
  os.precision(17);
  os << '[' << i.lower << ", " << i.upper << ']';
  return os.str();
}

std::string box(std::size_t k) { return "boxes[" + std::to_string(k) + "]"; }

/// The cases whose refusal is the transport's edge validation (dds/messages/validate.cpp).
void add_malformed_tubes(std::vector<TubeCase>& cases, const msg::Tube& real, std::size_t k,
                         std::uint64_t& plan_id) {
  const auto add = [&](std::string name, msg::Tube t, std::vector<std::string> expect) {
    t.plan_id = plan_id++;
    cases.push_back({std::move(name), [t] { return t; }, std::move(expect)});
  };
  msg::Tube t = real;
  t.boxes[k].state.x.lower = kNaN;
  add("NaN in a state box", t, {box(k) + ".state.x: NaN bound [nan, "});
  t = real;
  t.boxes[k].state.y.upper = kInf;
  add("+infinity in a state box", t, {box(k) + ".state.y: infinite bound [", ", inf]"});
  t = real;
  t.boxes[k].time.lower = -kInf;
  add("-infinity in a time interval", t, {box(k) + ".time: infinite bound [-inf, "});
  t = real;
  t.boxes[k].flat.dz1 = {0.5, -0.5};
  add("inverted interval", t, {box(k) + ".flat.dz1: lower 0.5 > upper -0.5"});
  t = real;
  t.boxes.clear();
  add("empty box list", t, {"boxes: 0 elements, expected 1 to "});
  t = real;
  const msg::Interval back{real.boxes[k - 1].time.lower - 0.5, real.boxes[k - 1].time.lower - 0.25};
  t.boxes[k].time = back;
  add("time going back", t,
      {box(k) + ".time: " + show(back), "does not follow " + box(k - 1) + ".time"});
}

}  // namespace

std::vector<TubeCase> tube_cases(const msg::Tube& real, std::uint64_t first_plan_id,
                                 std::size_t huge_boxes, std::function<std::size_t()> robot_box) {
  std::vector<TubeCase> cases;
  std::uint64_t plan_id = first_plan_id;
  const std::size_t k = real.boxes.size() / 2;
  // First, while the robot drives: moving it loads the machine for seconds. Copies of the last
  // box keep the time chain valid and every box obstacle-free: only the size is wrong.
  cases.push_back({std::to_string(huge_boxes) + " boxes",
                   [real, huge_boxes, id = plan_id++] {
                     msg::Tube t = real;
                     t.plan_id = id;
                     t.boxes.resize(huge_boxes, real.boxes.back());
                     return t;
                   },
                   {"boxes: " + std::to_string(huge_boxes) + " elements, expected 1 to "}});
  add_malformed_tubes(cases, real, k, plan_id);
  // Well formed, so only the tracker's own checks (tube_intake.hpp) can refuse these.
  const auto add = [&](std::string name, msg::Tube t, std::vector<std::string> expect) {
    t.plan_id = plan_id++;
    cases.push_back({std::move(name), [t] { return t; }, std::move(expect)});
  };
  msg::Tube t = real;
  const msg::PlanarBox& o = real.obstacles.front();
  t.boxes[k].state.x = {o.x.lower - 0.2, o.x.lower + 0.2};
  t.boxes[k].state.y = {o.y.lower + 0.1, o.y.lower + 0.4};
  add("a box overlapping an obstacle", t,
      {box(k) + ".state x " + show(t.boxes[k].state.x) + " y " + show(t.boxes[k].state.y) +
       " intersects obstacle 0 x " + show(o.x) + " y " + show(o.y)});
  t = real;
  t.header.frame_id = "odom";
  add("wrong frame_id", t, {"header.frame_id \"odom\" is not the tracker's frame \"map\""});
  // Starts 10 boxes ahead of the robot (it cannot get there before the tube arrives): its first
  // box holds neither the start nor the robot.
  cases.push_back({"a tube that does not contain the start",
                   [real, robot_box = std::move(robot_box), id = plan_id++] {
                     msg::Tube s = real;
                     s.plan_id = id;
                     const std::size_t cut = std::min(robot_box() + 10, real.boxes.size() - 1);
                     s.boxes.erase(s.boxes.begin(),
                                   s.boxes.begin() + static_cast<std::ptrdiff_t>(cut));
                     return s;
                   },
                   {"boxes[0].state.", "does not contain the start initial."}});
  return cases;
}

namespace {

using plant_node::testing::command;

/// Dropped by the edge validation: the plant's line names the field and value, not the seq.
void add_malformed_commands(std::vector<CommandCase>& cases, std::uint64_t& seq) {
  cases.push_back({"v NaN",
                   [s = seq++] { return command(s, kNaN, 0.0, 40, 100); },
                   "non_finite",
                   {"refused command non_finite: v: nan is not a finite number"}});
  cases.push_back({"u +infinity",
                   [s = seq++] { return command(s, 0.5, kInf, 40, 100); },
                   "non_finite",
                   {"refused command non_finite: u: inf is not a finite number"}});
  cases.push_back({"v -infinity",
                   [s = seq++] { return command(s, -kInf, 0.0, 40, 100); },
                   "non_finite",
                   {"refused command non_finite: v: -inf is not a finite number"}});
  cases.push_back({"NaN in the enclosure",
                   [s = seq++] {
                     msg::Command c = command(s, 0.5, 0.0, 40, 100);
                     c.enclosure[0].time.upper = kNaN;
                     return c;
                   },
                   "non_finite",
                   {"refused command non_finite: enclosure[0].time: NaN bound [0, nan]"}});
  cases.push_back({"+infinity in the enclosure",
                   [s = seq++] {
                     msg::Command c = command(s, 0.5, 0.0, 40, 100);
                     c.enclosure[0].box.y.upper = kInf;
                     return c;
                   },
                   "malformed",
                   {"refused command malformed: enclosure[0].box.y: infinite bound [0, inf]"}});
}

}  // namespace

std::vector<CommandCase> command_cases(const msg::Command& old, std::uint64_t first_seq) {
  std::vector<CommandCase> cases;
  std::uint64_t seq = first_seq;
  add_malformed_commands(cases, seq);
  // Judged by the plant's command gate: "refused command seq <seq>: <kind>: <values>".
  const auto judged = [](std::uint64_t s, const std::string& kind) {
    return "refused command seq " + std::to_string(s) + ": " + kind + ": ";
  };
  const auto add = [&](std::string name, const std::string& kind, std::string value,
                       const std::function<msg::Command(std::uint64_t)>& make) {
    const std::uint64_t s = seq++;
    cases.push_back({std::move(name),
                     [make, s] { return make(s); },
                     kind,
                     {judged(s, kind), std::move(value)}});
  };
  add("v above v_max", "out_of_bounds", "v 5 m/s",
      [](std::uint64_t s) { return command(s, 5.0, 0.0, 40, 100); });
  add("v below v_min", "out_of_bounds", "v 0.10000000000000001 m/s",
      [](std::uint64_t s) { return command(s, 0.1, 0.0, 40, 100); });
  add("u below u_min", "out_of_bounds", "u -3 rad/s",
      [](std::uint64_t s) { return command(s, 0.5, -3.0, 40, 100); });
  add("replay of an old command", "old_sequence", "seq " + std::to_string(old.seq) + " stamped ",
      [old](std::uint64_t) { return old; });
  cases.back().expect.front() = judged(old.seq, "old_sequence");
  add("start an hour ahead", "too_early", "starts in 3599.9",
      [](std::uint64_t s) { return command(s, 0.5, 0.0, 3'600'000, 100); });
  add("start an hour ago", "expired", "window ended 3599.",
      [](std::uint64_t s) { return command(s, 0.5, 0.0, -3'600'000, 100); });
  add("start 50 ms ago", "late", "start was 0.0",
      [](std::uint64_t s) { return command(s, 0.5, 0.0, -50, 100); });
  return cases;
}

}  // namespace vtt::rogue::testing
