#include "launch/run_outcome.hpp"

#include <gtest/gtest.h>
#include <signal.h>

namespace vtt::launch {
namespace {

// waitpid-style statuses, built the way the kernel encodes them.
constexpr int exited(int code) { return (code & 0xff) << 8; }
constexpr int signalled(int sig) { return sig & 0x7f; }

TEST(RunOutcome, StatusCodes) {
  EXPECT_EQ(status_code(exited(0)), 0);
  EXPECT_EQ(status_code(exited(7)), 7);
  EXPECT_EQ(status_code(signalled(SIGKILL)), 128 + SIGKILL);
  EXPECT_EQ(describe_status(signalled(SIGSEGV)), "killed by SIGSEGV (11)");
  EXPECT_EQ(describe_status(exited(3)), "exit code 3");
}

TEST(RunOutcome, TriggerStatusIsTheLaunchStatus) {
  RunOutcome o;
  o.trigger_exited("plant-3", exited(5));
  EXPECT_EQ(o.exit_status(), 5);
  RunOutcome k;
  k.trigger_exited("plant-3", signalled(SIGABRT));
  EXPECT_EQ(k.exit_status(), 128 + SIGABRT);
}

TEST(RunOutcome, CleanTriggerButAnotherNodeFailed) {
  RunOutcome o;
  o.node_died("tracker-2", signalled(SIGSEGV), false);
  o.trigger_exited("plant-3", exited(0));
  EXPECT_EQ(o.exit_status(), 1);
  EXPECT_NE(o.explanation().find("tracker-2 killed by SIGSEGV"), std::string::npos);
}

TEST(RunOutcome, RespawnedDeathsAreToleratedCleanExitsAreNotFailures) {
  RunOutcome o;
  o.node_died("tracker-2", signalled(SIGKILL), true);
  o.node_died("helper-4", exited(0), false);
  o.trigger_exited("plant-3", exited(0));
  EXPECT_EQ(o.exit_status(), 0);
}

TEST(RunOutcome, EscalationMakesACleanRunFail) {
  RunOutcome o;
  o.trigger_exited("plant-3", exited(0));
  o.escalated("planner-1", SIGTERM);
  EXPECT_EQ(o.exit_status(), 1);
  EXPECT_NE(o.explanation().find("planner-1 needed SIGTERM"), std::string::npos);
}

TEST(RunOutcome, FirstReasonWins) {
  RunOutcome o;
  o.launcher_signal(SIGINT);
  o.trigger_exited("plant-3", exited(0));  // exited during the shutdown: not the reason
  o.timed_out();
  EXPECT_EQ(o.reason(), EndReason::kSignal);
  EXPECT_EQ(o.exit_status(), 130);
}

TEST(RunOutcome, TimeoutAllExitedStartFailure) {
  RunOutcome t;
  t.timed_out();
  EXPECT_EQ(t.exit_status(), 124);
  RunOutcome a;
  a.all_exited();
  EXPECT_EQ(a.exit_status(), 0);
  RunOutcome af;
  af.node_died("x-1", exited(2), false);
  af.all_exited();
  EXPECT_EQ(af.exit_status(), 1);
  RunOutcome s;
  s.start_failed("x-1");
  EXPECT_EQ(s.exit_status(), 1);
}

}  // namespace
}  // namespace vtt::launch
