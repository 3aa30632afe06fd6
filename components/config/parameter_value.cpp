#include "config/parameter_value.hpp"

#include <type_traits>

#include "config/scalar_text.hpp"

namespace vtt::config {
namespace {

template <class T>
std::string scalar_text(const T& value) {
  if constexpr (std::is_same_v<T, bool>) {
    return value ? "true" : "false";
  } else if constexpr (std::is_same_v<T, std::int64_t>) {
    return std::to_string(value);
  } else if constexpr (std::is_same_v<T, double>) {
    return format_real(value);
  } else {
    return '"' + value + '"';
  }
}

// A scalar typed by the ROS rules; numbers that overflow are errors rather than strings.
ParameterValue scalar_value(const ConfigNode& node) {
  if (node.is_null()) node.fail("parameter has no value (write \"\" for an empty string)");
  const std::string text = node.as_string();
  if (!node.is_plain_scalar()) return text;
  switch (classify_plain_scalar(text)) {
    case ScalarKind::kBool:
      return *parse_bool(text);
    case ScalarKind::kInteger:
      return node.as_int64();
    case ScalarKind::kReal:
      return node.as_double(Infinity::kAllow);
    case ScalarKind::kString:
      break;
  }
  return text;
}

template <class T>
std::vector<T> array_of(const std::vector<ParameterValue>& items) {
  std::vector<T> values;
  values.reserve(items.size());
  for (const ParameterValue& item : items) {
    if constexpr (std::is_same_v<T, double>) {
      if (const auto* integer = std::get_if<std::int64_t>(&item)) {
        values.push_back(static_cast<double>(*integer));
        continue;
      }
    }
    values.push_back(std::get<T>(item));
  }
  return values;
}

ParameterValue array_value(const ConfigNode& node) {
  const std::vector<ConfigNode> elements = node.elements();
  if (elements.empty()) {
    node.fail("empty sequence: a parameter array needs at least one element to have a type");
  }
  std::vector<ParameterValue> items;
  items.reserve(elements.size());
  for (const ConfigNode& element : elements) {
    if (!element.is_scalar() || element.is_null()) {
      element.fail("expected a scalar array element, got " + element.describe());
    }
    items.push_back(scalar_value(element));
  }
  bool has_double = false;
  for (std::size_t i = 0; i < items.size(); ++i) {
    has_double = has_double || std::holds_alternative<double>(items[i]);
    const bool numbers =
        std::holds_alternative<std::int64_t>(items[i]) || std::holds_alternative<double>(items[i]);
    const bool first_numbers =
        std::holds_alternative<std::int64_t>(items[0]) || std::holds_alternative<double>(items[0]);
    if (items[i].index() != items[0].index() && !(numbers && first_numbers)) {
      elements[i].fail("array elements must all have one type: element 0 is " +
                       type_name(items[0]) + ", this one is " + type_name(items[i]));
    }
  }
  if (has_double) return array_of<double>(items);
  if (std::holds_alternative<bool>(items[0])) return array_of<bool>(items);
  if (std::holds_alternative<std::int64_t>(items[0])) return array_of<std::int64_t>(items);
  return array_of<std::string>(items);
}

}  // namespace

std::string type_name(const ParameterValue& value) {
  static constexpr const char* kNames[] = {"boolean",      "integer",       "double",
                                           "string",       "boolean array", "integer array",
                                           "double array", "string array"};
  return kNames[value.index()];
}

std::string to_text(const ParameterValue& value) {
  return std::visit(
      [](const auto& held) -> std::string {
        using T = std::decay_t<decltype(held)>;
        if constexpr (std::is_same_v<T, std::vector<bool>> ||
                      std::is_same_v<T, std::vector<std::int64_t>> ||
                      std::is_same_v<T, std::vector<double>> ||
                      std::is_same_v<T, std::vector<std::string>>) {
          std::string text = "[";
          for (std::size_t i = 0; i < held.size(); ++i) {
            if (i > 0) text += ", ";
            text += scalar_text<typename T::value_type>(held[i]);
          }
          return text + "]";
        } else {
          return scalar_text<T>(held);
        }
      },
      value);
}

ParameterValue parameter_value_from(const ConfigNode& node) {
  if (node.is_sequence()) return array_value(node);
  if (node.is_map()) node.fail("expected a parameter value, got a mapping");
  return scalar_value(node);
}

}  // namespace vtt::config
