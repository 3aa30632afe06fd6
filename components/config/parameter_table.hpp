#pragma once
/// A node's parameters declared once, as a table (OMPL's declareParam, as data): each entry
/// gives the name, the Settings field, the accepted values, the unit and the help; the default
/// is the Settings struct's own. From the table come the reading of a ParameterSet into the
/// struct (errors at the file:line that set the value), the unknown-parameter error, the --help
/// rows and the errors of the rules that relate several parameters.
/// ```cpp
/// using Table = config::ParameterTable<PlannerSettings>;
/// const Table table("/planner", {Table::number("status_period_s", &PlannerSettings::period_s,
///                                              config::positive_up_to(9), "s", "status")});
/// const PlannerSettings settings = table.read(parameters);  // table.help() for --help
/// ```
#include <cstdint>
#include <functional>
#include <optional>
#include <string>
#include <string_view>
#include <type_traits>
#include <utility>
#include <vector>

#include "config/parameter_set.hpp"
#include "config/path_parameter.hpp"

namespace vtt::config {

/// The values a number parameter accepts: [lo, hi], and > 0 as well when `positive`.
struct Range {
  double lo = 0.0;
  double hi = 0.0;
  bool positive = false;
  /// For --help: "(0, 1e+06]", "[1, 40]".
  std::string text() const;
};
/// > 0 and <= hi (and >= lo: a period so short that it would spin a core).
constexpr Range positive_up_to(double hi, double lo = 0.0) { return {lo, hi, true}; }
constexpr Range between(double lo, double hi) { return {lo, hi, false}; }

/// One --help row and one reader, type-erased over the field.
template <class Settings>
struct ParameterEntry {
  std::string name;
  std::string help;  ///< what it means; '\n' starts a continuation line
  /// The default (of a default-constructed Settings) and the accepted values, for --help.
  std::function<std::string(const Settings&)> shown;
  /// Reads the parameter into the settings; runs when it is set, or always when `always`.
  std::function<void(const ParameterSet&, Settings&)> read;
  bool always = false;
};

/// A rule between parameters: `broken` gives "" when it holds, else the problem, reported at the
/// first of `names` that the parameter files set (the defaults keep every rule).
template <class Settings>
struct ParameterRule {
  std::vector<std::string_view> names;
  std::function<std::string(const Settings&)> broken;
};

/// Throws the rule's ConfigError: at the first of `names` set in `p`, else at its origin.
[[noreturn]] void fail_rule(const ParameterSet& p, const std::vector<std::string_view>& names,
                            const std::string& problem);
/// A number for --help and messages: integers without a decimal point.
std::string shown_number(double value);
/// The --help text: a heading for `block`, then one row per (name, text), aligned.
std::string parameters_help(std::string_view block,
                            const std::vector<std::pair<std::string, std::string>>& rows);

/// The number parameter `name` (set in `p`) as T, checked against `range` at its line.
template <class T>
T read_number(const ParameterSet& p, std::string_view name, const Range& range) {
  if (range.positive) (void)p.required_positive(name);
  if constexpr (std::is_floating_point_v<T>) {
    return p.required_in_range<double>(name, range.lo, range.hi);
  } else {
    return static_cast<T>(p.required_in_range<std::int64_t>(
        name, static_cast<std::int64_t>(range.lo), static_cast<std::int64_t>(range.hi)));
  }
}

/// A field inside a member, for a table entry: `member(&S::tracker, &TrackerSettings::horizon_s)`
/// is `s.tracker.horizon_s`.
template <class... Members>
auto member(Members... path) {
  return [path...](auto& s) -> auto& { return (s.*....*path); };
}

template <class T>
struct OptionalValue {
  using type = T;
};
template <class T>
struct OptionalValue<std::optional<T>> {
  using type = T;
};

template <class Settings>
class ParameterTable {
 public:
  using Entry = ParameterEntry<Settings>;
  using Rule = ParameterRule<Settings>;
  /// A field: a data member pointer, or a callable `T&(Settings&)` for a nested member.
  template <class Field>
  using FieldType = std::remove_cvref_t<std::invoke_result_t<Field, Settings&>>;

  /// `block` names the node's block in the help heading ("/planner"); `defaults` are the values
  /// of the parameters not set (the struct's own unless given).
  ParameterTable(std::string block, std::vector<Entry> entries, std::vector<Rule> rules = {},
                 Settings defaults = {})
      : block_(std::move(block)),
        entries_(std::move(entries)),
        rules_(std::move(rules)),
        defaults_(std::move(defaults)) {}

  /// Rejects unknown parameters, reads every entry over the defaults, then checks the rules.
  Settings read(const ParameterSet& p) const {
    Settings settings = defaults_;
    std::vector<std::string_view> known;
    for (const Entry& entry : entries_) known.emplace_back(entry.name);
    p.expect_only(known);
    for (const Entry& entry : entries_) {
      if (entry.always || p.has(entry.name)) entry.read(p, settings);
    }
    for (const Rule& rule : rules_) {
      if (const std::string problem = rule.broken(settings); !problem.empty()) {
        fail_rule(p, rule.names, problem);
      }
    }
    return settings;
  }

  /// One row per parameter: name, help, unit, default and accepted values.
  std::string help() const {
    std::vector<std::pair<std::string, std::string>> rows;
    for (const Entry& entry : entries_) {
      const std::string shown = entry.shown(defaults_);
      rows.emplace_back(entry.name, entry.help + (shown.empty() ? "" : " (" + shown + ")"));
    }
    return parameters_help(block_, rows);
  }

  /// A number (double or integer, or a std::optional of one: unset until given) in `range`;
  /// `unit` ("s", "m", "m/s", or "") is shown in the help.
  template <class Field>
  static Entry number(std::string name, Field field, Range range, const std::string& unit,
                      std::string help) {
    using Value = typename OptionalValue<FieldType<Field>>::type;
    std::string text = std::move(help) + (unit.empty() ? "" : " [" + unit + "]");
    return {name, std::move(text),
            [field, range](const Settings& s) {
              const auto& value = std::invoke(field, s);
              std::string shown = "in " + range.text();
              if constexpr (std::is_same_v<FieldType<Field>, Value>) {
                return shown_number(static_cast<double>(value)) + "; " + shown;
              } else {
                return value ? shown_number(static_cast<double>(*value)) + "; " + shown : shown;
              }
            },
            [field, range, name](const ParameterSet& p, Settings& s) {
              std::invoke(field, s) = read_number<Value>(p, name, range);
            }};
  }

  /// A value read as it is (or a std::optional of one): bool, std::string, std::uint64_t,
  /// std::vector<double>.
  template <class Field>
  static Entry value(std::string name, Field field, std::string help) {
    using Value = typename OptionalValue<FieldType<Field>>::type;
    return {name, std::move(help),
            [field](const Settings& s) {
              const auto& v = std::invoke(field, s);
              if constexpr (std::is_same_v<FieldType<Field>, Value>) {
                return shown_value(v);
              } else {
                return v ? shown_value(*v) : std::string();
              }
            },
            [field, name](const ParameterSet& p, Settings& s) {
              std::invoke(field, s) = p.required<Value>(name);
            }};
  }

  /// A file path (path_parameter.hpp: relative to the folder of the file that set it);
  /// required unless `needed` says otherwise for the settings read so far.
  template <class Field>
  static Entry path(std::string name, Field field, std::string help,
                    bool (*needed)(const Settings&) = nullptr) {
    const std::string requirement = needed == nullptr ? "path (required): " : "path: ";
    return {name, requirement + std::move(help), [](const Settings&) { return std::string(); },
            [field, name, needed](const ParameterSet& p, Settings& s) {
              std::invoke(field, s) = path_parameter(p, name, needed == nullptr || needed(s));
            },
            /*always=*/true};
  }

  /// One of the named values: `choices` gives each spelling and its value.
  template <class Field>
  static Entry choice(std::string name, Field field,
                      std::vector<std::pair<std::string_view, FieldType<Field>>> choices,
                      std::string help) {
    std::string names;
    for (const auto& [spelling, ignored] : choices) {
      names += (names.empty() ? "" : " | ") + std::string(spelling);
    }
    return {name, names + ": " + std::move(help),
            [field, choices](const Settings& s) {
              for (const auto& [spelling, value] : choices) {
                if (value == std::invoke(field, s)) return std::string(spelling);
              }
              return std::string();
            },
            [field, choices, name, names](const ParameterSet& p, Settings& s) {
              const std::string text = p.required<std::string>(name);
              for (const auto& [spelling, value] : choices) {
                if (spelling == text) {
                  std::invoke(field, s) = value;
                  return;
                }
              }
              p.fail(*p.find(name), "expected " + names + ", got \"" + text + '"');
            }};
  }

 private:
  template <class Value>
  static std::string shown_value(const Value& v) {
    if constexpr (std::is_same_v<Value, bool>) {
      return v ? "true" : "false";
    } else if constexpr (std::is_same_v<Value, std::string>) {
      return v;
    } else if constexpr (std::is_same_v<Value, std::vector<double>>) {
      std::string list;
      for (const double x : v) list += (list.empty() ? "" : ", ") + shown_number(x);
      return '[' + list + ']';
    } else {
      return std::to_string(v);
    }
  }

  std::string block_;
  std::vector<Entry> entries_;
  std::vector<Rule> rules_;
  Settings defaults_;
};

}  // namespace vtt::config
