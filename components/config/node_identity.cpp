#include "config/node_identity.hpp"

#include <optional>
#include <stdexcept>
#include <string_view>
#include <utility>

#include "config/ros_names.hpp"

namespace vtt::config {
namespace {

void check_default(const std::optional<std::string>& problem, const std::string& what) {
  if (problem) throw std::invalid_argument(what + ": " + *problem);
}

// The target of the first `from` rule (__node or __ns) that applies to a node called `node`.
std::optional<std::string> first_rule_for(std::string_view from, const std::string& node,
                                          const RosArguments& args) {
  for (const RemapRule& rule : args.remaps) {
    if (rule.from == from && (rule.node.empty() || rule.node == node)) return rule.to;
  }
  return std::nullopt;
}

}  // namespace

NodeIdentity::NodeIdentity(std::string default_name, std::string default_namespace,
                           const RosArguments& args)
    : name_(std::move(default_name)), namespace_(std::move(default_namespace)) {
  check_default(node_name_problem(name_), "default node name \"" + name_ + '"');
  check_default(namespace_problem(namespace_), "default namespace \"" + namespace_ + '"');
  // As rcl_node_init: the name rule's node prefix refers to the name the code gives, the
  // namespace rule's to the name after that rule (rcl_remap_node_namespace gets the new name).
  name_ = first_rule_for("__node", name_, args).value_or(name_);
  namespace_ = first_rule_for("__ns", name_, args).value_or(namespace_);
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
