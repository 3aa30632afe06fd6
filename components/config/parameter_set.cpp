#include "config/parameter_set.hpp"

#include <algorithm>
#include <cmath>
#include <tuple>
#include <utility>

#include "config/scalar_text.hpp"
#include "config/spelling.hpp"

namespace vtt::config {

ParameterSet::ParameterSet(std::string node_name, std::string origin)
    : node_name_(std::move(node_name)), origin_(std::move(origin)) {}

void ParameterSet::set(Parameter parameter) {
  std::string name = parameter.name;
  parameters_.insert_or_assign(std::move(name), std::move(parameter));
}

const Parameter* ParameterSet::find(std::string_view name) const {
  const auto it = parameters_.find(name);
  return it == parameters_.end() ? nullptr : &it->second;
}

std::vector<const Parameter*> ParameterSet::all() const {
  std::vector<const Parameter*> list;
  list.reserve(parameters_.size());
  for (const auto& entry : parameters_) list.push_back(&entry.second);
  return list;
}

const Parameter& ParameterSet::require(std::string_view name) const {
  if (const Parameter* parameter = find(name)) return *parameter;
  std::string problem = "missing required parameter";
  if (!node_name_.empty()) problem += " of node " + node_name_;
  if (block_where_.file.empty()) {
    if (origin_ != "<no parameter file>") problem += " (no block for it in the parameter files)";
    throw ConfigError(SourceLocation{origin_, 0, 0}, std::string(name), problem);
  }
  throw ConfigError(block_where_, std::string(name), problem + " in its block");
}

void ParameterSet::fail(const Parameter& parameter, const std::string& problem) const {
  throw ConfigError(parameter.where, parameter.name, problem);
}

void ParameterSet::fail_type(const Parameter& parameter, std::string_view expected) const {
  fail(parameter, "expected " + std::string(expected) + ", got " + type_name(parameter.value) +
                      ' ' + to_text(parameter.value));
}

void ParameterSet::fail_out_of_range(const Parameter& parameter, double lo, double hi) const {
  fail(parameter, "expected a value in [" + format_real(lo) + ", " + format_real(hi) + "], got " +
                      to_text(parameter.value));
}

std::int64_t ParameterSet::get_int64(const Parameter& parameter) const {
  return get_exact<std::int64_t>(parameter, "an integer");
}

double ParameterSet::get_double(const Parameter& parameter) const {
  double value = 0.0;
  if (const auto* integer = std::get_if<std::int64_t>(&parameter.value)) {
    value = static_cast<double>(*integer);
  } else {
    value = get_exact<double>(parameter, "a number");
  }
  if (!std::isfinite(value)) fail(parameter, "expected a finite number, got " + format_real(value));
  return value;
}

std::vector<double> ParameterSet::get_doubles(const Parameter& parameter) const {
  if (const auto* integers = std::get_if<std::vector<std::int64_t>>(&parameter.value)) {
    return std::vector<double>(integers->begin(), integers->end());
  }
  std::vector<double> values = get_exact<std::vector<double>>(parameter, "a double array");
  for (const double value : values) {
    if (!std::isfinite(value)) {
      fail(parameter, "expected finite numbers, got " + to_text(parameter.value));
    }
  }
  return values;
}

Bounds ParameterSet::get_bounds(const Parameter& parameter) const {
  const bool numeric = std::holds_alternative<std::vector<double>>(parameter.value) ||
                       std::holds_alternative<std::vector<std::int64_t>>(parameter.value);
  if (!numeric) fail_type(parameter, "an array of 2 numbers [lower, upper]");
  const std::vector<double> values = get_doubles(parameter);
  if (values.size() != 2) fail_type(parameter, "an array of 2 numbers [lower, upper]");
  if (values[0] > values[1]) {
    fail(parameter, "inverted interval: lower bound " + format_real(values[0]) +
                        " is greater than upper bound " + format_real(values[1]));
  }
  return Bounds{values[0], values[1]};
}

double ParameterSet::required_positive(std::string_view name) const {
  const Parameter& parameter = require(name);
  const double value = get_double(parameter);
  if (!(value > 0.0)) {
    fail(parameter, "expected a positive number (> 0), got " + to_text(parameter.value));
  }
  return value;
}

void ParameterSet::expect_only(std::initializer_list<std::string_view> known) const {
  expect_only(std::vector<std::string_view>(known));
}

void ParameterSet::expect_only(const std::vector<std::string_view>& known) const {
  // Report the unknown parameter that comes first in its file, as a compiler would.
  const Parameter* first = nullptr;
  for (const auto& [name, parameter] : parameters_) {
    if (parameter.from_wildcard || name == "use_sim_time") continue;
    if (std::find(known.begin(), known.end(), name) != known.end()) continue;
    const auto key = [](const Parameter* p) {
      return std::make_tuple(p->where.file, p->where.line, p->where.column);
    };
    if (first == nullptr || key(&parameter) < key(first)) first = &parameter;
  }
  if (first == nullptr) return;
  std::string problem = "unknown parameter \"" + first->name + '"';
  if (!node_name_.empty()) problem += " for node " + node_name_;
  fail(*first,
       problem + did_you_mean(first->name, known) + "; known parameters: " + join_names(known));
}

}  // namespace vtt::config
