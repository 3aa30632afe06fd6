#include "tracker/tube_intake.hpp"

#include <sstream>
#include <stdexcept>
#include <utility>

namespace vtt::tracker_node {

namespace {

/// [lower, upper] with every digit a double needs (the offending value, not a rounded one).
std::string show(const Interval& i) {
  std::ostringstream os;
  os.precision(17);
  os << '[' << i.lower() << ", " << i.upper() << ']';
  return os.str();
}

/// Precondition (validate()): lower <= upper, no NaN, so the interval is never empty.
Interval interval(const msg::Interval& i) { return {i.lower, i.upper}; }

std::string planar(const Interval& x, const Interval& y) {
  return "x " + show(x) + " y " + show(y);
}

}  // namespace

TubeIntake::TubeIntake(std::string frame_id, const Scenario& scenario)
    : frame_id_(std::move(frame_id)),
      workspace_(scenario.workspace),
      obstacles_(scenario.obstacles),
      index_(obstacles_) {
  if (frame_id_.empty()) throw std::invalid_argument("TubeIntake: empty frame_id");
}

std::optional<std::string> TubeIntake::check(const msg::Tube& m) const {
  if (m.header.frame_id != frame_id_) {
    return "header.frame_id \"" + m.header.frame_id + "\" is not the tracker's frame \"" +
           frame_id_ + "\"";
  }
  if (auto p = check_start(m)) return p;
  for (std::size_t k = 0; k < m.boxes.size(); ++k) {
    if (auto p = check_box(k, m.boxes[k])) return p;
  }
  return std::nullopt;
}

std::optional<std::string> TubeIntake::check_start(const msg::Tube& m) const {
  if (m.boxes.empty()) return std::string("boxes: the tube has none");  // validate() refuses it
  const msg::StateBox& first = m.boxes.front().state;
  const std::pair<const char*, std::pair<msg::Interval, msg::Interval>> dims[] = {
      {"x", {m.initial.x, first.x}},
      {"y", {m.initial.y, first.y}},
      {"theta", {m.initial.theta, first.theta}}};
  for (const auto& [name, pair] : dims) {
    const Interval start = interval(pair.first);
    const Interval box = interval(pair.second);
    if (!start.subset_of(box)) {
      return std::string("boxes[0].state.") + name + " " + show(box) +
             " does not contain the start initial." + name + " " + show(start);
    }
  }
  return std::nullopt;
}

std::optional<std::string> TubeIntake::check_box(std::size_t k, const msg::TubeBox& b) const {
  const Interval x = interval(b.state.x);
  const Interval y = interval(b.state.y);
  const std::string where = "boxes[" + std::to_string(k) + "].state ";
  if (!x.subset_of(workspace_(0)) || !y.subset_of(workspace_(1))) {
    return where + planar(x, y) + " is not inside the workspace " +
           planar(workspace_(0), workspace_(1));
  }
  // Closed boxes: disjoint only if strictly separated along x or y (touching collides). The
  // index names the obstacle a scan in order would find first (a map has ~1000 boxes, a tube up
  // to kMaxTubeBoxes).
  if (const std::optional<std::size_t> o = index_.first_met(x, y)) {
    return where + planar(x, y) + " intersects obstacle " + std::to_string(*o) + " " +
           planar(obstacles_[*o](0), obstacles_[*o](1));
  }
  return std::nullopt;
}

std::string TubeIntake::refuse(const std::string& source, const std::string& reason) {
  ++refused_;
  last_refusal_ = reason;
  return "refused tube " + source + ": " + reason;
}

void TubeIntake::add_status(msg::DiagnosticStatus& status) const {
  status.values.push_back({std::string(intake_key::kRefused), std::to_string(refused_)});
  status.values.push_back({std::string(intake_key::kLastRefusal), last_refusal_});
}

}  // namespace vtt::tracker_node
