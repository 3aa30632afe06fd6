#include "config/config_node.hpp"

#include <algorithm>
#include <cmath>
#include <utility>

#include "config/scalar_text.hpp"
#include "config/spelling.hpp"

namespace vtt::config {
namespace {

constexpr std::size_t kMaxQuotedLength = 60;

std::string quoted(const std::string& text) {
  if (text.size() <= kMaxQuotedLength) return '"' + text + '"';
  return '"' + text.substr(0, kMaxQuotedLength) + "...\"";
}

std::string unknown_key_message(const std::string& key,
                                const std::vector<std::string_view>& allowed) {
  return "unknown key " + quoted(key) + did_you_mean(key, allowed) +
         "; allowed keys: " + join_names(allowed);
}

}  // namespace

ConfigNode::ConfigNode(const YAML::Node& node, std::shared_ptr<const std::string> file,
                       std::string key_path, YAML::Mark key_mark)
    : node_(node), file_(std::move(file)), key_path_(std::move(key_path)), key_mark_(key_mark) {}

SourceLocation ConfigNode::location() const {
  YAML::Mark mark = key_mark_;
  if (node_.IsDefined() && (!node_.IsNull() || mark.line < 0)) mark = node_.Mark();
  SourceLocation where{*file_, 0, 0};
  if (mark.line >= 0) {
    where.line = mark.line + 1;
    where.column = mark.column + 1;
  }
  return where;
}

void ConfigNode::fail(const std::string& problem) const {
  throw ConfigError(location(), key_path_, problem);
}

void ConfigNode::fail_out_of_range(double lo, double hi) const {
  fail("expected a value in [" + format_real(lo) + ", " + format_real(hi) + "], got " + describe());
}

std::string ConfigNode::describe() const {
  if (is_null()) return "nothing (null)";
  if (node_.IsSequence()) {
    const std::size_t n = node_.size();
    return "a sequence of " + std::to_string(n) + (n == 1 ? " element" : " elements");
  }
  if (node_.IsMap()) return "a mapping";
  const std::string& text = node_.Scalar();
  if (!is_plain_scalar()) return "the quoted string " + quoted(text);
  return classify_plain_scalar(text) == ScalarKind::kString ? quoted(text) : text;
}

bool ConfigNode::is_plain_scalar() const {
  // yaml-cpp tags quoted scalars "!" and plain ones "?"; an explicit !!str also means text.
  const std::string& tag = node_.Tag();
  return node_.IsScalar() && tag != "!" && tag != "tag:yaml.org,2002:str";
}

ConfigNode ConfigNode::child(const YAML::Node& node, std::string_view key,
                             YAML::Mark key_mark) const {
  std::string path = key_path_;
  if (!path.empty()) path += '.';
  path += key;
  return ConfigNode(node, file_, std::move(path), key_mark);
}

ConfigNode ConfigNode::element(const YAML::Node& node, std::size_t index) const {
  return ConfigNode(node, file_, key_path_ + '[' + std::to_string(index) + ']');
}

void ConfigNode::require_map(std::string_view what) const {
  if (!node_.IsMap()) fail("expected a mapping" + std::string(what) + ", got " + describe());
}

bool ConfigNode::has(std::string_view key) const { return find(key).has_value(); }

std::optional<ConfigNode> ConfigNode::find(std::string_view key) const {
  if (is_null()) return std::nullopt;
  require_map(" with key \"" + std::string(key) + '"');
  for (auto it = node_.begin(); it != node_.end(); ++it) {
    if (it->first.IsScalar() && it->first.Scalar() == key) {
      if (it->second.IsNull()) return std::nullopt;
      return child(it->second, key, it->first.Mark());
    }
  }
  return std::nullopt;
}

ConfigNode ConfigNode::at(std::string_view key) const {
  if (is_null()) fail("expected a mapping with key \"" + std::string(key) + "\", got nothing");
  require_map(" with key \"" + std::string(key) + '"');
  for (auto it = node_.begin(); it != node_.end(); ++it) {
    if (it->first.IsScalar() && it->first.Scalar() == key)
      return child(it->second, key, it->first.Mark());
  }
  fail("missing required key \"" + std::string(key) + '"');
}

ConfigNode ConfigNode::at(std::size_t index) const {
  if (!node_.IsSequence()) fail("expected a sequence, got " + describe());
  if (index >= node_.size()) {
    fail("expected at least " + std::to_string(index + 1) + " elements, got " + describe());
  }
  return element(node_[index], index);
}

std::vector<ConfigNode> ConfigNode::elements() const {
  std::vector<ConfigNode> items;
  if (is_null()) return items;
  if (!node_.IsSequence()) fail("expected a sequence, got " + describe());
  items.reserve(node_.size());
  for (std::size_t i = 0; i < node_.size(); ++i) items.push_back(element(node_[i], i));
  return items;
}

std::vector<std::pair<std::string, ConfigNode>> ConfigNode::entries() const {
  std::vector<std::pair<std::string, ConfigNode>> items;
  if (is_null()) return items;
  require_map("");
  for (auto it = node_.begin(); it != node_.end(); ++it) {
    if (!it->first.IsScalar()) {
      ConfigNode(it->first, file_, key_path_).fail("mapping keys must be scalars");
    }
    items.emplace_back(it->first.Scalar(), child(it->second, it->first.Scalar(), it->first.Mark()));
  }
  return items;
}

void ConfigNode::expect_only(std::initializer_list<std::string_view> allowed) const {
  expect_only(std::vector<std::string_view>(allowed));
}

void ConfigNode::expect_only(const std::vector<std::string_view>& allowed) const {
  if (is_null()) return;
  require_map("");
  for (auto it = node_.begin(); it != node_.end(); ++it) {
    const std::string key = it->first.IsScalar() ? it->first.Scalar() : std::string("?");
    if (std::find(allowed.begin(), allowed.end(), key) == allowed.end()) {
      child(it->first, key, it->first.Mark()).fail(unknown_key_message(key, allowed));
    }
  }
}

bool ConfigNode::as_bool() const {
  if (is_plain_scalar()) {
    if (const std::optional<bool> value = parse_bool(node_.Scalar())) return *value;
  }
  fail("expected a boolean (true or false), got " + describe());
}

std::int64_t ConfigNode::as_int64() const {
  if (is_plain_scalar()) {
    const std::string& text = node_.Scalar();
    if (const std::optional<std::int64_t> value = parse_integer(text)) return *value;
    if (has_integer_syntax(text)) fail("integer " + text + " is out of the 64-bit range");
  }
  fail("expected an integer, got " + describe());
}

double ConfigNode::as_double(Infinity infinity) const {
  if (!is_plain_scalar()) fail("expected a number, got " + describe());
  const std::string& text = node_.Scalar();
  const std::optional<double> value = parse_real(text);
  if (!value) {
    if (classify_plain_scalar(text) != ScalarKind::kString) {
      fail("number " + text + " is out of the range of a double");
    }
    fail("expected a number, got " + describe());
  }
  if (std::isnan(*value)) fail("expected a number, got " + text + " (NaN is never allowed)");
  if (std::isinf(*value) && infinity == Infinity::kReject) {
    fail("expected a finite number, got " + text);
  }
  return *value;
}

std::string ConfigNode::as_string() const {
  if (node_.IsScalar()) return node_.Scalar();
  fail("expected a string, got " + describe());
}

Bounds ConfigNode::as_bounds(Infinity infinity) const {
  if (!node_.IsSequence() || node_.size() != 2) {
    fail("expected a sequence of 2 numbers [lower, upper], got " + describe());
  }
  const ConfigNode lower = at(std::size_t{0});
  const ConfigNode upper = at(std::size_t{1});
  const Bounds bounds{lower.as_double(infinity), upper.as_double(infinity)};
  if (bounds.lower > bounds.upper) {
    fail("inverted interval: lower bound " + lower.describe() + " is greater than upper bound " +
         upper.describe());
  }
  return bounds;
}

double ConfigNode::as_positive() const {
  const double value = as_double();
  if (!(value > 0.0)) fail("expected a positive number (> 0), got " + describe());
  return value;
}

double ConfigNode::as_non_negative() const {
  const double value = as_double();
  if (!(value >= 0.0)) fail("expected a non-negative number (>= 0), got " + describe());
  return value;
}

}  // namespace vtt::config
