#include "launch/command_line.hpp"

#include <filesystem>

namespace vtt::launch {

namespace {

void add_ros_args(const NodeDescription& node, std::vector<std::string>& ros) {
  if (!node.name.empty()) {
    ros.insert(ros.end(), {"-r", "__node:=" + node.name});
  }
  if (!node.ros_namespace.empty()) {
    ros.insert(ros.end(), {"-r", "__ns:=" + node.ros_namespace});
  }
  for (const std::string& f : node.param_files) {
    ros.insert(ros.end(), {"--params-file", f});
  }
  for (const InlineParam& p : node.params) {
    ros.insert(ros.end(), {"-p", p.name + ":=" + p.value});
  }
  for (const Remap& r : node.remaps) {
    ros.insert(ros.end(), {"-r", r.from + ":=" + r.to});
  }
  ros.insert(ros.end(), node.ros_args.begin(), node.ros_args.end());
}

}  // namespace

ChildCommand build_command(const NodeDescription& node, int index, const std::string& exec_path,
                           const std::vector<EnvVar>& global_env) {
  ChildCommand cmd;
  const std::string base =
      node.name.empty() ? std::filesystem::path(node.exec).filename().string() : node.name;
  cmd.label = base + "-" + std::to_string(index);

  cmd.argv = node.launch_prefix;
  cmd.argv.push_back(exec_path);
  cmd.argv.insert(cmd.argv.end(), node.args.begin(), node.args.end());
  if (node.dds) {
    cmd.argv.insert(cmd.argv.end(), {"--dds", *node.dds});
  }
  std::vector<std::string> ros;
  add_ros_args(node, ros);
  if (!ros.empty()) {
    cmd.argv.emplace_back("--ros-args");
    cmd.argv.insert(cmd.argv.end(), ros.begin(), ros.end());
  }

  cmd.env = global_env;
  cmd.env.insert(cmd.env.end(), node.env.begin(), node.env.end());
  if (node.dds) {
    cmd.env.push_back({"VTT_DDS_VENDOR", *node.dds});
  }
  return cmd;
}

std::string shell_quote(const std::string& s) {
  constexpr const char* kSafe =
      "abcdefghijklmnopqrstuvwxyzABCDEFGHIJKLMNOPQRSTUVWXYZ0123456789_-+=/.,:@%";
  if (!s.empty() && s.find_first_not_of(kSafe) == std::string::npos) {
    return s;
  }
  std::string out = "'";
  for (const char c : s) {
    if (c == '\'') {
      out += "'\\''";
    } else {
      out += c;
    }
  }
  return out + "'";
}

std::string format_command(const ChildCommand& cmd) {
  std::string out;
  for (const EnvVar& e : cmd.env) {
    out += e.name + "=" + shell_quote(e.value) + " ";
  }
  for (size_t i = 0; i < cmd.argv.size(); ++i) {
    out += (i > 0 ? " " : "") + shell_quote(cmd.argv[i]);
  }
  return out;
}

}  // namespace vtt::launch
