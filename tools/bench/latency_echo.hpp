#pragma once
// The ping-pong peer of vtt_bench_latency (a second process, `vtt_bench_latency --echo`): for
// every pose enclosure on /vtt/pose it writes, from the reader's callback, a Command on /vtt/cmd
// of the tracker's size (the same number of enclosure steps) with start = pose stamp + period,
// which is what the plant peer matches. The transport round trip without the tracker. With a
// topic prefix other than /vtt (the paired ping-pong), <prefix>/pose and <prefix>/cmd instead.
#include <atomic>
#include <cstddef>
#include <string>

#include "dds/transport/participant_options.hpp"

namespace vtt::bench {

/// Runs until `stop`; 0 on a clean stop. poll_ms > 0: the callback only stores the newest pose
/// and a loop answers it, sleeping poll_ms between polls, as the tracker's run loop does (to
/// tell the polling's share of the tracker's latency from the transport's). Throws
/// std::runtime_error when DDS refuses.
int run_echo(const dds::ParticipantOptions& participant, const std::string& qos_file,
             double period_s, std::size_t steps, int poll_ms, const std::string& topic_prefix,
             const std::atomic<bool>& stop);

}  // namespace vtt::bench
