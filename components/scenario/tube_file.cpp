#include "scenario/tube_file.hpp"

#include <array>
#include <charconv>
#include <fstream>
#include <sstream>
#include <stdexcept>

#include "config/yaml_loader.hpp"

namespace vtt::scenario {

namespace {

using config::ConfigNode;

std::string num(double v) {
  if (std::isinf(v)) return v > 0 ? ".inf" : "-.inf";
  std::array<char, 32> buf{};
  const auto r = std::to_chars(buf.data(), buf.data() + buf.size(), v);  // shortest round trip
  return {buf.data(), r.ptr};
}

std::string interval(const Interval& i) {
  if (i.is_entire()) return "any";
  return "[" + num(i.lower()) + ", " + num(i.upper()) + "]";
}

std::string planar(const PlanarBox& b) {
  return "{x: " + interval(b(0)) + ", y: " + interval(b(1)) + "}";
}

std::string state(const StateBox& b) {
  return "{x: " + interval(b(0)) + ", y: " + interval(b(1)) + ", theta: " + interval(b(2)) + "}";
}

Interval read_interval(const ConfigNode& node) {
  if (node.is_scalar() && node.as_string() == "any") return Interval::entire();
  const config::Bounds b = node.as_bounds(config::Infinity::kAllow);
  return {b.lower, b.upper};
}

PlanarBox read_planar(const ConfigNode& node) {
  node.expect_only({"x", "y"});
  // Every value is read before the box is filled: an Eigen comma initializer left short by an
  // exception asserts in its destructor (found by the config fuzzer).
  const Interval x = read_interval(node.at("x"));
  const Interval y = read_interval(node.at("y"));
  PlanarBox b;
  b << x, y;
  return b;
}

StateBox read_state(const ConfigNode& node) {
  node.expect_only({"x", "y", "theta"});
  const Interval x = read_interval(node.at("x"));
  const Interval y = read_interval(node.at("y"));
  const Interval theta = read_interval(node.at("theta"));
  StateBox b;
  b << x, y, theta;  // values first: see read_planar
  return b;
}

TubeBox read_box(const ConfigNode& node) {
  node.expect_only({"t", "x", "y", "theta", "dz1", "dz2"});
  TubeBox b;
  b.time = read_interval(node.at("t"));
  const Interval x = read_interval(node.at("x"));
  const Interval y = read_interval(node.at("y"));
  const Interval theta = read_interval(node.at("theta"));
  const Interval dz1 = read_interval(node.at("dz1"));
  const Interval dz2 = read_interval(node.at("dz2"));
  b.state << x, y, theta;  // values first: see read_planar
  b.flat << x, y, dz1, dz2;
  return b;
}

planning::PlanEdge read_edge(const ConfigNode& node, std::size_t box_count) {
  node.expect_only(
      {"v", "u", "t_start", "step", "first_box", "box_count", "chained", "nominal", "start"});
  planning::PlanEdge e;
  e.command = {node.required<double>("v"), node.required<double>("u")};
  e.t_start = node.required<double>("t_start");
  e.step_s = node.required_positive("step");
  e.first_box = node.required<int>("first_box");
  e.box_count = node.required<int>("box_count");
  if (e.first_box < 0 || e.box_count < 1 ||
      static_cast<std::size_t>(e.first_box) + static_cast<std::size_t>(e.box_count) >= box_count) {
    node.fail("first_box/box_count outside the tube's boxes");
  }
  e.chained = node.required<bool>("chained");
  const std::vector<double> n = node.required<std::vector<double>>("nominal");
  if (n.size() != 3) node.at("nominal").fail("expected [x, y, theta]");
  e.nominal_start = {n[0], n[1], n[2]};
  e.start_box = read_state(node.at("start"));
  return e;
}

}  // namespace

TubeFile make_tube_file(const Scenario& scenario, const planning::PlanResult& plan) {
  return {scenario.name, scenario.workspace, scenario.obstacles, scenario.initial,
          scenario.goal, plan.tube,          plan.edges};
}

std::string tube_file_text(const TubeFile& f) {
  std::ostringstream out;
  out << "# vtt tube file (components/scenario/tube_file.hpp)\nformat: vtt_tube\nversion: 1\n"
      << "scenario: \"" << f.scenario_name << "\"\nplan_id: " << f.tube.plan_id << "\n"
      << "workspace: " << planar(f.workspace)
      << "\nobstacles:" << (f.obstacles.empty() ? " []" : "") << "\n";
  for (const PlanarBox& o : f.obstacles) out << "  - " << planar(o) << "\n";
  out << "initial: " << state(f.initial) << "\ngoal: " << state(f.goal) << "\nboxes:\n";
  for (const TubeBox& b : f.tube.boxes) {
    out << "  - {t: " << interval(b.time) << ", x: " << interval(b.state(0))
        << ", y: " << interval(b.state(1)) << ", theta: " << interval(b.state(2))
        << ", dz1: " << interval(b.flat(2)) << ", dz2: " << interval(b.flat(3)) << "}\n";
  }
  out << "edges:" << (f.edges.empty() ? " []" : "") << "\n";
  for (const planning::PlanEdge& e : f.edges) {
    out << "  - {v: " << num(e.command.v) << ", u: " << num(e.command.u)
        << ", t_start: " << num(e.t_start) << ", step: " << num(e.step_s)
        << ", first_box: " << e.first_box << ", box_count: " << e.box_count
        << ", chained: " << (e.chained ? "true" : "false") << ", nominal: ["
        << num(e.nominal_start(0)) << ", " << num(e.nominal_start(1)) << ", "
        << num(e.nominal_start(2)) << "], start: " << state(e.start_box) << "}\n";
  }
  return out.str();
}

void write_tube_file(const std::filesystem::path& path, const TubeFile& file) {
  std::ofstream out(path);
  out << tube_file_text(file);
  out.close();
  if (!out) throw std::runtime_error("cannot write tube file '" + path.string() + "'");
}

TubeFile read_tube_file(const std::filesystem::path& path) {
  return tube_file_from(config::load_yaml_file(path));
}

TubeFile tube_file_from(const ConfigNode& root) {
  root.expect_only({"format", "version", "scenario", "plan_id", "workspace", "obstacles", "initial",
                    "goal", "boxes", "edges"});
  if (root.required<std::string>("format") != "vtt_tube")
    root.at("format").fail("expected vtt_tube");
  if (root.required<int>("version") != 1) root.at("version").fail("only version 1 is known");
  TubeFile f;
  f.scenario_name = root.required<std::string>("scenario");
  f.tube.plan_id = root.required<std::uint64_t>("plan_id");
  f.workspace = read_planar(root.at("workspace"));
  for (const ConfigNode& o : root.at("obstacles").elements()) f.obstacles.push_back(read_planar(o));
  f.initial = read_state(root.at("initial"));
  f.goal = read_state(root.at("goal"));
  for (const ConfigNode& b : root.at("boxes").elements()) f.tube.boxes.push_back(read_box(b));
  if (f.tube.boxes.empty()) root.at("boxes").fail("a tube needs at least one box");
  for (const ConfigNode& e : root.at("edges").elements()) {
    f.edges.push_back(read_edge(e, f.tube.boxes.size()));
  }
  return f;
}

}  // namespace vtt::scenario
