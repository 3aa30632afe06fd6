#pragma once

#include <yaml-cpp/yaml.h>

#include <cstdint>
#include <initializer_list>
#include <limits>
#include <memory>
#include <optional>
#include <string>
#include <string_view>
#include <type_traits>
#include <utility>
#include <vector>

#include "config/bounds.hpp"
#include "config/config_error.hpp"

namespace vtt::config {

/// Whether a number may be +-infinity (`.inf`, `-.inf`). NaN (`.nan`) is always rejected.
enum class Infinity { kReject, kAllow };

/// A YAML node that knows the file it came from and its key path (`obstacles[1].x`), so every
/// error it reports says file:line:column, the key path and what was expected vs what was found.
/// Cheap to copy (yaml-cpp nodes are references into the loaded document).
///
/// Number conventions (see scalar_text.hpp): only plain scalars are numbers or booleans; a quoted
/// "1.0" where a number is expected is an error, not a silent conversion. Integers are accepted
/// where reals are expected, never the other way round. Reals must be finite unless the getter is
/// given Infinity::kAllow.
class ConfigNode {
 public:
  /// Wraps `node`, read from `file`, reached by `key_path` (empty for the document root).
  /// `key_mark` is where its key is: errors about a null value (`key:`) are reported there,
  /// since yaml-cpp places an empty value at the start of the next token.
  ConfigNode(const YAML::Node& node, std::shared_ptr<const std::string> file, std::string key_path,
             YAML::Mark key_mark = YAML::Mark::null_mark());

  bool is_map() const { return node_.IsMap(); }
  bool is_sequence() const { return node_.IsSequence(); }
  bool is_scalar() const { return node_.IsScalar(); }
  /// True for `key:`, `key: ~`, `key: null` and for an empty document.
  bool is_null() const { return !node_.IsDefined() || node_.IsNull(); }
  /// True for an unquoted scalar: only those are read as numbers or booleans.
  bool is_plain_scalar() const;
  /// Number of elements of a sequence or entries of a mapping, 0 otherwise.
  std::size_t size() const { return node_.size(); }

  const std::string& file() const { return *file_; }
  const std::string& key_path() const { return key_path_; }
  /// Where this node starts in its file (1-based line and column).
  SourceLocation location() const;
  const YAML::Node& yaml() const { return node_; }

  /// Throws a ConfigError located at this node: for checks that involve several values
  /// (`start.fail("the start box is inside obstacle 2")`).
  [[noreturn]] void fail(const std::string& problem) const;

  // --- navigation; each throws ConfigError when this node has the wrong shape ---------------
  /// Whether this mapping has `key` (false for a null node, error for other non-mappings).
  bool has(std::string_view key) const;
  /// The value of a required key; a missing key is reported at this mapping's position.
  ConfigNode at(std::string_view key) const;
  /// The value of an optional key, nullopt when the key is absent or its value is null.
  std::optional<ConfigNode> find(std::string_view key) const;
  /// Element `index` of a sequence.
  ConfigNode at(std::size_t index) const;
  /// The elements of a sequence (a null node reads as an empty sequence).
  std::vector<ConfigNode> elements() const;
  /// The entries of a mapping in file order (a null node reads as an empty mapping).
  std::vector<std::pair<std::string, ConfigNode>> entries() const;
  /// Rejects the first key of this mapping not in `allowed`, at the key's own line, with a
  /// "did you mean" hint. Call it in every struct loader so a typo is never silently ignored.
  void expect_only(std::initializer_list<std::string_view> allowed) const;
  void expect_only(const std::vector<std::string_view>& allowed) const;

  // --- this node's value ---------------------------------------------------------------------
  bool as_bool() const;
  std::int64_t as_int64() const;
  double as_double(Infinity infinity = Infinity::kReject) const;
  /// Any scalar's text (a plain `123` reads as "123"); null, sequences and mappings are errors.
  std::string as_string() const;
  /// A sequence of exactly 2 numbers [lower, upper] with lower <= upper.
  Bounds as_bounds(Infinity infinity = Infinity::kReject) const;
  /// A real > 0 (finite).
  double as_positive() const;
  /// A real >= 0 (finite).
  double as_non_negative() const;

  /// Typed read: bool, any integer type (range-checked), float/double (finite), std::string,
  /// Bounds, or std::vector of those.
  template <class T>
  T as() const;

  /// `at(key).as<T>()`.
  template <class T>
  T required(std::string_view key) const {
    return at(key).as<T>();
  }
  /// The key's value, or `fallback` when the key is absent or null.
  template <class T>
  T optional(std::string_view key, T fallback) const {
    const std::optional<ConfigNode> value = find(key);
    return value ? value->as<T>() : std::move(fallback);
  }
  double required_positive(std::string_view key) const { return at(key).as_positive(); }
  double required_non_negative(std::string_view key) const { return at(key).as_non_negative(); }
  /// A number in the closed range [lo, hi].
  template <class T>
  T required_in_range(std::string_view key, T lo, T hi) const {
    const ConfigNode item = at(key);
    const T value = item.as<T>();
    if (value < lo || value > hi) {
      item.fail_out_of_range(static_cast<double>(lo), static_cast<double>(hi));
    }
    return value;
  }

  /// How this node reads in a message: `"abc"`, `a mapping`, `a sequence of 3 elements`, ...
  std::string describe() const;

  [[noreturn]] void fail_out_of_range(double lo, double hi) const;

 private:
  template <class T>
  struct IsVector : std::false_type {};
  template <class T>
  struct IsVector<std::vector<T>> : std::true_type {};

  template <class T>
  T as_integer() const {
    const std::int64_t value = as_int64();
    if constexpr (std::is_unsigned_v<T>) {
      if (value < 0 || static_cast<std::uint64_t>(value) > std::numeric_limits<T>::max()) {
        fail_out_of_range(0.0, static_cast<double>(std::numeric_limits<T>::max()));
      }
    } else {
      if (value < std::numeric_limits<T>::min() || value > std::numeric_limits<T>::max()) {
        fail_out_of_range(static_cast<double>(std::numeric_limits<T>::min()),
                          static_cast<double>(std::numeric_limits<T>::max()));
      }
    }
    return static_cast<T>(value);
  }

  ConfigNode child(const YAML::Node& node, std::string_view key, YAML::Mark key_mark) const;
  ConfigNode element(const YAML::Node& node, std::size_t index) const;
  void require_map(std::string_view what) const;

  YAML::Node node_;
  std::shared_ptr<const std::string> file_;
  std::string key_path_;
  YAML::Mark key_mark_;
};

template <class T>
T ConfigNode::as() const {
  if constexpr (std::is_same_v<T, bool>) {
    return as_bool();
  } else if constexpr (std::is_integral_v<T>) {
    return as_integer<T>();
  } else if constexpr (std::is_floating_point_v<T>) {
    return static_cast<T>(as_double());
  } else if constexpr (std::is_same_v<T, std::string>) {
    return as_string();
  } else if constexpr (std::is_same_v<T, Bounds>) {
    return as_bounds();
  } else if constexpr (IsVector<T>::value) {
    T values;
    for (const ConfigNode& item : elements()) values.push_back(item.as<typename T::value_type>());
    return values;
  } else {
    static_assert(IsVector<T>::value, "ConfigNode::as<T>: unsupported type");
  }
}

}  // namespace vtt::config
