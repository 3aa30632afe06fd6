#include "config/node_identity.hpp"

#include <stdexcept>
#include <utility>

#include "config/ros_names.hpp"

namespace vtt::config {
namespace {

void check_default(const std::optional<std::string>& problem, const std::string& what) {
  if (problem) throw std::invalid_argument(what + ": " + *problem);
}

}  // namespace

NodeIdentity::NodeIdentity(std::string default_name, std::string default_namespace,
                           const RosArguments& args)
    : name_(std::move(default_name)), namespace_(std::move(default_namespace)) {
  check_default(node_name_problem(name_), "default node name \"" + name_ + '"');
  check_default(namespace_problem(namespace_), "default namespace \"" + namespace_ + '"');
  const std::string original_name = name_;
  bool renamed = false;
  bool moved = false;
  for (const RemapRule& rule : args.remaps) {
    if (!rule.node.empty() && rule.node != original_name) continue;
    if (rule.from == "__node" && !renamed) {
      name_ = rule.to;
      renamed = true;
    } else if (rule.from == "__ns" && !moved) {
      namespace_ = rule.to;
      moved = true;
    }
  }
  for (const RemapRule& rule : args.remaps) {
    if (rule.from == "__node" || rule.from == "__ns") continue;
    if (!rule.node.empty() && rule.node != name_) continue;
    try {
      remaps_.push_back(ExpandedRemap{expand_topic_name(rule.from, name_, namespace_),
                                      expand_topic_name(rule.to, name_, namespace_)});
    } catch (const std::invalid_argument& error) {
      throw ArgumentError(rule.argument_index, rule.from + ":=" + rule.to, error.what());
    }
  }
}

std::string NodeIdentity::fully_qualified_name() const {
  return fully_qualified_node_name(name_, namespace_);
}

std::string NodeIdentity::resolve_topic(std::string_view name) const {
  std::string expanded = expand_topic_name(name, name_, namespace_);
  for (const ExpandedRemap& remap : remaps_) {
    if (remap.from == expanded) return remap.to;
  }
  return expanded;
}

std::string NodeIdentity::dds_topic(std::string_view name) const {
  return "rt" + resolve_topic(name);
}

}  // namespace vtt::config
