#include "figure/live_tube.hpp"

#include <chrono>
#include <mutex>
#include <thread>

#include "dds/messages/traits.hpp"
#include "dds/transport/participant.hpp"
#include "dds/transport/qos_profiles.hpp"

namespace vtt::figure {

namespace {

Interval from_wire(const msg::Interval& i) { return {i.lower, i.upper}; }

PlanarBox planar(const msg::PlanarBox& b) {
  PlanarBox p;
  p << from_wire(b.x), from_wire(b.y);
  return p;
}

StateBox state(const msg::StateBox& b) {
  StateBox s;
  s << from_wire(b.x), from_wire(b.y), from_wire(b.theta);
  return s;
}

}  // namespace

std::optional<msg::Tube> receive_tube(const dds::ParticipantOptions& options,
                                      const std::string& qos_file, double timeout_s) {
  const dds::QosProfiles qos = dds::load_qos_profiles(qos_file);
  dds::Participant participant(options);
  std::mutex mutex;
  std::optional<msg::Tube> tube;
  auto reader = participant.create_reader<msg::Tube>(
      "/vtt/tube", qos.at("tube"), [&](const msg::Tube& t, const dds::SampleInfo&) {
        if (msg::validate(t)) return;  // malformed: ignore, keep waiting
        const std::lock_guard<std::mutex> lock(mutex);
        if (!tube) tube = t;
      });
  const auto until = std::chrono::steady_clock::now() + std::chrono::duration<double>(timeout_s);
  while (std::chrono::steady_clock::now() < until) {
    {
      const std::lock_guard<std::mutex> lock(mutex);
      if (tube) return tube;
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  }
  const std::lock_guard<std::mutex> lock(mutex);
  return tube;
}

scenario::TubeFile tube_file_from(const msg::Tube& t) {
  scenario::TubeFile f;
  f.scenario_name = "live " + std::to_string(t.plan_id);
  f.workspace = planar(t.workspace);
  for (const msg::PlanarBox& o : t.obstacles) f.obstacles.push_back(planar(o));
  f.initial = state(t.initial);
  f.goal = state(t.goal);
  f.tube.plan_id = t.plan_id;
  for (const msg::TubeBox& b : t.boxes) {
    TubeBox box;
    box.time = from_wire(b.time);
    box.state = state(b.state);
    box.flat << from_wire(b.flat.z1), from_wire(b.flat.z2), from_wire(b.flat.dz1),
        from_wire(b.flat.dz2);
    f.tube.boxes.push_back(box);
  }
  return f;
}

}  // namespace vtt::figure
