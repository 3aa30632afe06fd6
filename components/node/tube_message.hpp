#pragma once
/// The tube as the planner publishes it on /vtt/tube (planner_interface.hpp), as a plain wire
/// struct: the planner sends it, and tests and the latency bench make the tubes they send with it.
#include <string>

#include "core/scenario/scenario.hpp"
#include "core/tube/tube.hpp"
#include "dds/messages/standard.hpp"
#include "dds/messages/vtt_msgs.hpp"

namespace vtt::node {

/// The tube message: scenario geometry, and every tube box with its time interval (seconds since
/// `stamp`), state box and flat-output box, bounds copied exactly.
msg::Tube tube_message(const Scenario& scenario, const Tube& tube, msg::Time stamp,
                       const std::string& frame_id);

}  // namespace vtt::node
