// CommandGate: every refusal reason, the boundaries of the window, the stop command, and a
// restarted tracker's sequence.
#include "plant/command_gate.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "command_helpers.hpp"

namespace vtt::plant_node {
namespace {

using testing::kEpoch;
using testing::kMs;
using testing::make_command;
using testing::wide_tube;

GateLimits limits() {
  GateLimits l;
  l.controls = {0.2, 1.0, -1.0, 1.0};
  l.max_horizon_ns = 500 * kMs;
  l.max_lead_ns = 500 * kMs;
  return l;
}

/// A gate that knows the wide tube (command_helpers.hpp), so the timing and bounds rules alone
/// decide here; the tube rules have their own tests (tube_check_test.cpp).
struct Gate : CommandGate {
  explicit Gate(const GateLimits& l) : CommandGate(l) {
    install_tube(prepare_tube(wide_tube()), std::nullopt);
  }
};

/// The robot at (1, 1) heading up, measured at the epoch, nothing scheduled.
OwnMotion own() {
  return {StateBox(Interval(0.98, 1.02), Interval(0.98, 1.02), Interval(1.56, 1.58)), kEpoch, {}};
}

std::optional<Refusal> judge(CommandGate& g, const msg::Command& c, std::int64_t now) {
  return g.judge(c, now, own()).refusal;
}

TEST(CommandGate, AcceptsAValidCommandAndTheStopCommand) {
  Gate g(limits());
  const std::int64_t now = kEpoch + 1000 * kMs;
  EXPECT_EQ(judge(g, make_command(1, 0.5, 0.3, now + 20 * kMs, 100 * kMs, now), now), std::nullopt);
  EXPECT_EQ(judge(g, make_command(1, 0.0, 0.0, now + 20 * kMs, 40 * kMs, now), now), std::nullopt);
  // Bounds are closed.
  EXPECT_EQ(judge(g, make_command(1, 0.2, -1.0, now, 100 * kMs, now), now), std::nullopt);
  EXPECT_EQ(judge(g, make_command(1, 1.0, 1.0, now, 100 * kMs, now), now), std::nullopt);
}

TEST(CommandGate, RefusesNonFiniteControls) {
  Gate g(limits());
  const std::int64_t now = kEpoch;
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const double inf = std::numeric_limits<double>::infinity();
  EXPECT_EQ(judge(g, make_command(1, nan, 0.0, now, 100 * kMs, now), now), Refusal::kNonFinite);
  EXPECT_EQ(judge(g, make_command(1, 0.5, -inf, now, 100 * kMs, now), now), Refusal::kNonFinite);
}

TEST(CommandGate, RefusesOutOfBoundsControls) {
  Gate g(limits());
  const std::int64_t now = kEpoch;
  for (const auto& [v, u] : {std::pair{0.1, 0.0}, std::pair{1.0000001, 0.0}, std::pair{-0.5, 0.0},
                             std::pair{0.5, 1.01}, std::pair{0.5, -2.0}, std::pair{0.0, 1.5}}) {
    const Verdict verdict = g.judge(make_command(1, v, u, now, 100 * kMs, now), now, own());
    EXPECT_EQ(verdict.refusal, Refusal::kOutOfBounds) << v << " " << u;
    EXPECT_NE(verdict.detail.find("outside"), std::string::npos) << verdict.detail;
  }
}

TEST(CommandGate, RefusesBadHorizons) {
  Gate g(limits());
  const std::int64_t now = kEpoch;
  EXPECT_EQ(judge(g, make_command(1, 0.5, 0, now, 0, now), now), Refusal::kBadHorizon);
  EXPECT_EQ(judge(g, make_command(1, 0.5, 0, now, 501 * kMs, now), now), Refusal::kBadHorizon);
  EXPECT_EQ(judge(g, make_command(1, 0.5, 0, now, 500 * kMs, now), now), std::nullopt);
}

TEST(CommandGate, RefusesLateExpiredAndTooEarlyCommands) {
  Gate g(limits());
  const std::int64_t now = kEpoch + 5000 * kMs;
  // Started 1 ns ago: late, even though most of its window is ahead.
  EXPECT_EQ(judge(g, make_command(1, 0.5, 0, now - 1, 100 * kMs, now), now), Refusal::kLate);
  // Its window ends exactly now: nothing of it can be applied.
  EXPECT_EQ(judge(g, make_command(1, 0.5, 0, now - 100 * kMs, 100 * kMs, now), now),
            Refusal::kExpired);
  EXPECT_EQ(judge(g, make_command(1, 0.5, 0, now - 3000 * kMs, 100 * kMs, now), now),
            Refusal::kExpired);
  // Starts exactly now: accepted; beyond the lead limit: refused.
  EXPECT_EQ(judge(g, make_command(1, 0.5, 0, now, 100 * kMs, now), now), std::nullopt);
  EXPECT_EQ(judge(g, make_command(1, 0.5, 0, now + 500 * kMs, 100 * kMs, now), now), std::nullopt);
  EXPECT_EQ(judge(g, make_command(1, 0.5, 0, now + 501 * kMs, 100 * kMs, now), now),
            Refusal::kTooEarly);
}

TEST(CommandGate, RefusesReplaysButAcceptsARestartedTracker) {
  Gate g(limits());
  const std::int64_t now = kEpoch + 1000 * kMs;
  const msg::Command first = make_command(7, 0.5, 0, now + 20 * kMs, 100 * kMs, now);
  g.accept(first);
  // The same command again, and an older one with an older stamp.
  EXPECT_EQ(judge(g, first, now), Refusal::kOldSequence);
  EXPECT_EQ(judge(g, make_command(6, 0.5, 0, now + 20 * kMs, 100 * kMs, now - kMs), now),
            Refusal::kOldSequence);
  // Newer sequence number: fine; sequence restarted with a later stamp: a new tracker.
  EXPECT_EQ(judge(g, make_command(8, 0.5, 0, now + 20 * kMs, 100 * kMs, now), now), std::nullopt);
  EXPECT_EQ(judge(g, make_command(1, 0.5, 0, now + 20 * kMs, 100 * kMs, now + kMs), now),
            std::nullopt);
}

TEST(CommandGate, RefusesCommandsInsideACancelledWindow) {
  Gate g(limits());
  const std::int64_t now = kEpoch + 1000 * kMs;
  g.cancel_until(now + 80 * kMs);
  EXPECT_EQ(judge(g, make_command(1, 0.5, 0, now + 79 * kMs, 100 * kMs, now), now),
            Refusal::kCancelled);
  EXPECT_EQ(judge(g, make_command(1, 0.5, 0, now + 80 * kMs, 100 * kMs, now), now), std::nullopt);
}

TEST(CommandGate, RejectsInconsistentLimits) {
  GateLimits l = limits();
  l.controls.v_min = 2.0;
  EXPECT_THROW(CommandGate{l}, std::invalid_argument);
  l = limits();
  l.max_horizon_ns = 0;
  EXPECT_THROW(CommandGate{l}, std::invalid_argument);
}

}  // namespace
}  // namespace vtt::plant_node
