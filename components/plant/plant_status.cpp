#include "plant/plant_status.hpp"

#include <sstream>

#include "node/plant_interface.hpp"
#include "node/wire_time.hpp"

namespace vtt::plant_node {

namespace {

void add(msg::DiagnosticStatus& s, std::string_view key, std::string value) {
  s.values.push_back({std::string(key), std::move(value)});
}

void add(msg::DiagnosticStatus& s, std::string_view key, std::uint64_t value) {
  add(s, key, std::to_string(value));
}

std::string micros(std::int64_t ns) {
  std::ostringstream os;
  os.precision(1);
  os << std::fixed << static_cast<double>(ns) * 1e-3;
  return os.str();
}

}  // namespace

msg::DiagnosticArray make_plant_status(const PlantController& controller,
                                       const std::string& node_name, const PublishCounts& counts,
                                       std::int64_t stamp_ns, std::int64_t epoch_ns) {
  namespace k = status_key;
  const PlantCounters& c = controller.counters();
  msg::DiagnosticStatus s;
  s.name = node_name;
  s.hardware_id = "vtt simulated Dubins car";
  s.message = controller.state_text();
  const bool troubled = c.safe_stops > 0 || c.refused_total() > 0;
  s.level = troubled && !controller.goal_reached() ? msg::DiagnosticStatus::kWarn
                                                   : msg::DiagnosticStatus::kOk;
  add(s, k::kState, controller.state_text());
  add(s, k::kGoalReached, controller.goal_reached() ? "true" : "false");
  std::ostringstream t;
  t.precision(3);
  t << std::fixed << static_cast<double>(controller.time_ns() - epoch_ns) * 1e-9;
  add(s, k::kTime, t.str());
  add(s, k::kPoses, counts.poses);
  add(s, k::kGroundTruth, counts.ground_truth);
  std::ostringstream late;
  late.precision(1);
  late << std::fixed << static_cast<double>(counts.max_pose_lateness_ns) * 1e-6;
  add(s, k::kMaxPoseLateness, late.str());
  std::ostringstream write;
  write.precision(1);
  write << std::fixed << static_cast<double>(counts.max_write_ns) * 1e-6;
  add(s, k::kMaxWrite, write.str());
  add(s, k::kMaxWriteTopic, counts.max_write_topic);
  add(s, k::kReceived, c.received);
  add(s, k::kAccepted, c.accepted);
  add(s, k::kRefused, c.refused_total());
  for (int r = 0; r < kRefusalKinds; ++r) {
    add(s, std::string(k::kRefusedPrefix) + std::string(to_string(static_cast<Refusal>(r))),
        c.refused[static_cast<std::size_t>(r)]);
  }
  add(s, k::kDeadlineMisses, c.deadline_misses);
  add(s, k::kTrackerLost, c.tracker_lost);
  add(s, k::kIdleSilences, c.idle_silences);
  add(s, k::kSafeStops, c.safe_stops);
  add(s, k::kResumes, c.resumes);
  add(s, k::kLastRefusal, controller.last_refusal());
  const TubeCheck& tube = controller.tube_check();
  add(s, k::kTubePlanId, tube.plan_id());
  add(s, k::kTubeBoxes, static_cast<std::uint64_t>(tube.boxes()));
  add(s, k::kTubesRefused, tube.tubes_refused());
  const CheckCost& cost = tube.cost();
  add(s, k::kRevalidations, cost.count);
  add(s, k::kRevalidationMeanUs,
      micros(cost.count > 0 ? cost.total_ns / static_cast<std::int64_t>(cost.count) : 0));
  add(s, k::kRevalidationMaxUs, micros(cost.max_ns));
  const ControllerSettings& settings = controller.settings();
  add(s, k::kDisturbanceMode, std::string(plant::to_string(settings.disturbance_mode)));
  std::ostringstream scale;
  scale << settings.applied_disturbance_scale;
  add(s, k::kAppliedDisturbanceScale, scale.str());
  add(s, k::kSensorMode, std::string(plant::to_string(settings.sensor_mode)));
  msg::DiagnosticArray a;
  a.header.stamp = node::time_from_ns(stamp_ns);
  a.status.push_back(std::move(s));
  return a;
}

}  // namespace vtt::plant_node
