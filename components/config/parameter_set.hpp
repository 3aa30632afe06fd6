#pragma once

#include <cstdint>
#include <initializer_list>
#include <limits>
#include <map>
#include <string>
#include <string_view>
#include <type_traits>
#include <utility>
#include <vector>

#include "config/bounds.hpp"
#include "config/config_error.hpp"
#include "config/parameter_value.hpp"

namespace vtt::config {

/// The parameters one node receives (merged from parameter files and -p overrides), with typed
/// getters whose errors point at the file:line that set the value:
/// `config/planner.yaml:7:5: max_iterations: expected an integer, got double 2.5`.
/// Integers are accepted where doubles are expected (rclcpp would refuse `speed: 1`; a config
/// author should not have to write `1.0`); nothing else converts.
class ParameterSet {
 public:
  /// `node_name` (fully qualified) and `origin` (the files, for "missing" errors) appear in
  /// messages.
  explicit ParameterSet(std::string node_name = "", std::string origin = "<no parameter file>");

  const std::string& node_name() const { return node_name_; }
  const std::string& origin() const { return origin_; }
  /// Where the block that gave this node its parameters starts (`/planner:` in a parameter
  /// file): a missing required parameter is reported there. Unset: only the origin is named.
  void set_block_location(SourceLocation where) { block_where_ = std::move(where); }

  /// Adds or replaces the parameter of that name.
  void set(Parameter parameter);
  const Parameter* find(std::string_view name) const;
  bool has(std::string_view name) const { return find(name) != nullptr; }
  /// All parameters, sorted by name.
  std::vector<const Parameter*> all() const;

  /// Typed read of a required parameter: bool, any integer type (range-checked), double,
  /// std::string, Bounds (a double array [lower, upper], finite, lower <= upper), or
  /// std::vector<bool | std::int64_t | double | std::string>.
  template <class T>
  T required(std::string_view name) const {
    return get<T>(require(name));
  }
  /// The parameter, or `fallback` when it is not set.
  template <class T>
  T optional(std::string_view name, T fallback) const {
    const Parameter* parameter = find(name);
    return parameter != nullptr ? get<T>(*parameter) : fallback;
  }
  /// A finite double > 0.
  double required_positive(std::string_view name) const;
  /// A number in the closed range [lo, hi].
  template <class T>
  T required_in_range(std::string_view name, T lo, T hi) const {
    const Parameter& parameter = require(name);
    const T value = get<T>(parameter);
    if (value < lo || value > hi)
      fail_out_of_range(parameter, static_cast<double>(lo), static_cast<double>(hi));
    return value;
  }

  /// Rejects the first parameter not in `known`, at the line that set it. Parameters from
  /// blocks that can reach nodes of other names (`/**`, `/ns/*`: meant for several kinds of
  /// node) and `use_sim_time` (every ROS 2 node has it) are never unknown.
  void expect_only(std::initializer_list<std::string_view> known) const;
  void expect_only(const std::vector<std::string_view>& known) const;

  /// Throws a ConfigError located where `parameter` was set.
  [[noreturn]] void fail(const Parameter& parameter, const std::string& problem) const;

 private:
  const Parameter& require(std::string_view name) const;
  [[noreturn]] void fail_type(const Parameter& parameter, std::string_view expected) const;
  [[noreturn]] void fail_out_of_range(const Parameter& parameter, double lo, double hi) const;
  double get_double(const Parameter& parameter) const;
  std::int64_t get_int64(const Parameter& parameter) const;
  Bounds get_bounds(const Parameter& parameter) const;
  std::vector<double> get_doubles(const Parameter& parameter) const;

  template <class T>
  T get_exact(const Parameter& parameter, std::string_view expected) const {
    if (const T* value = std::get_if<T>(&parameter.value)) return *value;
    fail_type(parameter, expected);
  }

  template <class T>
  T get(const Parameter& parameter) const {
    if constexpr (std::is_same_v<T, bool>) {
      return get_exact<bool>(parameter, "a boolean");
    } else if constexpr (std::is_integral_v<T>) {
      const std::int64_t value = get_int64(parameter);
      const bool fits =
          std::is_unsigned_v<T>
              ? value >= 0 && static_cast<std::uint64_t>(value) <= std::numeric_limits<T>::max()
              : value >= static_cast<std::int64_t>(std::numeric_limits<T>::min()) &&
                    value <= static_cast<std::int64_t>(std::numeric_limits<T>::max());
      if (!fits) {
        fail_out_of_range(parameter, static_cast<double>(std::numeric_limits<T>::min()),
                          static_cast<double>(std::numeric_limits<T>::max()));
      }
      return static_cast<T>(value);
    } else if constexpr (std::is_same_v<T, double>) {
      return get_double(parameter);
    } else if constexpr (std::is_same_v<T, std::string>) {
      return get_exact<std::string>(parameter, "a string");
    } else if constexpr (std::is_same_v<T, Bounds>) {
      return get_bounds(parameter);
    } else if constexpr (std::is_same_v<T, std::vector<double>>) {
      return get_doubles(parameter);
    } else if constexpr (std::is_same_v<T, std::vector<bool>>) {
      return get_exact<T>(parameter, "a boolean array");
    } else if constexpr (std::is_same_v<T, std::vector<std::int64_t>>) {
      return get_exact<T>(parameter, "an integer array");
    } else {
      static_assert(std::is_same_v<T, std::vector<std::string>>,
                    "ParameterSet: unsupported parameter type");
      return get_exact<T>(parameter, "a string array");
    }
  }

  std::string node_name_;
  std::string origin_;
  SourceLocation block_where_;
  std::map<std::string, Parameter, std::less<>> parameters_;
};

}  // namespace vtt::config
