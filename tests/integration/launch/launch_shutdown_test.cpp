// vtt_launch's shutdown: SIGINT, then SIGTERM, then SIGKILL, with nothing left behind.
// Timing checks are lower bounds set by the launcher's own timeouts (it must not escalate
// early) plus generous upper bounds; they never depend on how fast the machine is.

#include <signal.h>
#include <unistd.h>

#include <fstream>
#include <regex>

#include "launch_test_fixture.hpp"

namespace vtt::launch::testing {
namespace {

// The CLOCK_MONOTONIC time stamp a fake node printed for `signal` ("signal SIGINT t=...").
double signal_time(const std::string& out, const std::string& label, const std::string& signal) {
  const std::regex re("\\[" + label + "\\] signal " + signal + " t=([0-9.]+)");
  std::smatch m;
  if (!std::regex_search(out, m, re)) {
    return -1.0;
  }
  return std::stod(m[1]);
}

pid_t read_pid(const std::string& file) {
  std::ifstream in(file);
  pid_t pid = -1;
  in >> pid;
  return pid;
}

TEST_F(LaunchTest, ChildIgnoringSigintGetsSigtermAfterTheTimeout) {
  const int status =
      run(R"(launch:
  - node: {exec: vtt_fake_node, name: stubborn, args: "--ignore-sigint"}
  - node: {exec: vtt_fake_node, name: polite}
)",
          {"--timeout", "0.5", "--sigterm-timeout", "1.5", "--sigkill-timeout", "20"});
  EXPECT_EQ(status, 124) << last_->err();  // --timeout ended the launch
  const std::string& out = last_->out();
  const double t_int = signal_time(out, "stubborn-1", "SIGINT");
  const double t_term = signal_time(out, "stubborn-1", "SIGTERM");
  ASSERT_GT(t_int, 0.0) << out;
  ASSERT_GT(t_term, 0.0) << out;
  EXPECT_GE(t_term - t_int, 1.5 - 0.05);  // never before the SIGINT timeout
  EXPECT_LT(t_term - t_int, 1.5 + 10.0);  // and not forgotten
  EXPECT_NE(out.find("[stubborn-1] signal SIGINT t="), std::string::npos);
  EXPECT_NE(out.find("[polite-2] signal SIGINT"), std::string::npos);
  EXPECT_EQ(out.find("[polite-2] signal SIGTERM"), std::string::npos);  // it had left already
  EXPECT_NE(last_->err().find("process[stubborn-1] failed to terminate 1.5 seconds after "
                              "receiving 'SIGINT', escalating to 'SIGTERM'"),
            std::string::npos)
      << last_->err();
  EXPECT_NE(last_->err().find("unclean shutdown: stubborn-1 needed SIGTERM"), std::string::npos);
}

TEST_F(LaunchTest, ChildIgnoringSigintAndSigtermIsKilled) {
  const std::string pid_file = dir_.file("pid");
  const int status = run(R"(launch:
  - node: {exec: vtt_fake_node, name: deaf, args: "--ignore-sigint --ignore-sigterm --pid-file )" +
                             pid_file + R"("}
  - node: {exec: vtt_fake_node, name: plant, args: "--exit-after 0.3", on_exit: shutdown}
)",
                         {"--sigterm-timeout", "0.5", "--sigkill-timeout", "0.5"});
  // The trigger exited 0, but a node needed SIGKILL: not a clean run.
  EXPECT_EQ(status, 1) << last_->err();
  const std::string& out = last_->out();
  const double t_int = signal_time(out, "deaf-1", "SIGINT");
  const double t_term = signal_time(out, "deaf-1", "SIGTERM");
  ASSERT_GT(t_int, 0.0) << out;
  ASSERT_GT(t_term, 0.0) << out;
  EXPECT_GE(t_term - t_int, 0.5 - 0.05);
  EXPECT_NE(out.find("[deaf-1] signal SIGTERM t="), std::string::npos);
  EXPECT_NE(last_->err().find("escalating to 'SIGKILL'"), std::string::npos) << last_->err();
  EXPECT_NE(last_->err().find("process stopped by the launcher's SIGKILL"), std::string::npos);
  const pid_t pid = read_pid(pid_file);
  ASSERT_GT(pid, 0);
  EXPECT_FALSE(process_exists(pid));
}

TEST_F(LaunchTest, SigintToTheLauncherStopsEveryChildAndExits130) {
  auto l = launch(R"(launch:
  - node: {exec: vtt_fake_node, name: a}
  - node: {exec: vtt_fake_node, name: b, respawn: true}
)");
  ASSERT_TRUE(l->wait_for("ready", 30, 2));
  const pid_t a = started_pid(l->err(), "a-1");
  const pid_t b = started_pid(l->err(), "b-2");
  l->signal(SIGINT);
  EXPECT_EQ(l->wait(60), 130) << l->err();
  EXPECT_NE(l->out().find("[a-1] signal SIGINT"), std::string::npos);
  EXPECT_NE(l->out().find("[b-2] signal SIGINT"), std::string::npos);
  EXPECT_EQ(count_of(l->err(), "[b-2]: process started"), 1);  // no respawn during shutdown
  EXPECT_EQ(l->err().find("escalating"), std::string::npos) << l->err();
  EXPECT_FALSE(process_exists(a));
  EXPECT_FALSE(process_exists(b));
}

TEST_F(LaunchTest, StoppedChildIsContinuedSoItCanHandleSigint) {
  auto l = launch("launch:\n  - node: {exec: vtt_fake_node, name: stalled}\n",
                  {"--sigterm-timeout", "20"});
  ASSERT_TRUE(l->wait_for("[stalled-1] ready", 30));
  const pid_t pid = started_pid(l->err(), "stalled-1");
  ASSERT_GT(pid, 0);
  ASSERT_EQ(::kill(pid, SIGSTOP), 0);
  l->signal(SIGTERM);
  EXPECT_EQ(l->wait(60), 128 + SIGTERM) << l->err();
  EXPECT_NE(l->out().find("[stalled-1] signal SIGINT"), std::string::npos) << l->out();
  EXPECT_EQ(l->err().find("escalating"), std::string::npos) << l->err();
}

// A helper that left the node's process group and ignores SIGINT and SIGTERM: the launcher,
// as subreaper, adopts it when the node dies and kills it at the end.
TEST_F(LaunchTest, NoOrphanedDescendantsAreLeftBehind) {
  const std::string grandchild = dir_.file("grandchild");
  const int status =
      run(R"(launch:
  - node: {exec: vtt_fake_node, name: parent, args: "--grandchild )" +
              grandchild + R"(", on_exit: shutdown, if: "true"}
)",
          {"--timeout", "0.5", "--sigterm-timeout", "0.3", "--sigkill-timeout", "0.3"});
  EXPECT_EQ(status, 124) << last_->err();
  const pid_t pid = read_pid(grandchild);
  ASSERT_GT(pid, 0);
  EXPECT_FALSE(process_exists(pid)) << "grandchild " << pid << " survived the launch";
}

TEST_F(LaunchTest, SecondSigintEscalatesAtOnce) {
  auto l = launch(
      "launch:\n  - node: {exec: vtt_fake_node, name: stubborn, args: "
      "\"--ignore-sigint\"}\n",
      {"--sigterm-timeout", "60", "--sigkill-timeout", "60"});
  ASSERT_TRUE(l->wait_for("[stubborn-1] ready", 30));
  l->signal(SIGINT);
  ASSERT_TRUE(l->wait_for("[stubborn-1] signal SIGINT", 30));
  l->signal(SIGINT);
  EXPECT_EQ(l->wait(30), 130) << l->err();
  EXPECT_NE(l->out().find("[stubborn-1] signal SIGTERM"), std::string::npos) << l->out();
  EXPECT_NE(l->err().find("again during shutdown, escalating now"), std::string::npos);
}

// PR_SET_PDEATHSIG: even a SIGKILLed launcher leaves no running node behind.
TEST_F(LaunchTest, NodesGetSigtermWhenTheLauncherIsKilled) {
  const std::string pid_file = dir_.file("pid");
  auto l = launch("launch:\n  - node: {exec: vtt_fake_node, name: n, args: \"--pid-file " +
                  pid_file + "\"}\n");
  ASSERT_TRUE(l->wait_for("[n-1] ready", 30));
  const pid_t pid = read_pid(pid_file);
  ASSERT_GT(pid, 0);
  l->signal(SIGKILL);
  EXPECT_EQ(l->wait(30), 128 + SIGKILL);
  // The node is reparented to init, which reaps it once it has exited on SIGTERM.
  for (int i = 0; i < 200 && process_exists(pid); ++i) {
    ::usleep(50'000);
  }
  EXPECT_FALSE(process_exists(pid)) << "node " << pid << " outlived its launcher";
}

}  // namespace
}  // namespace vtt::launch::testing
