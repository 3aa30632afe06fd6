// YAML in the shape rosidl_runtime_py's message_to_yaml (yaml.dump, block style) gives, and JSON.
#include "ros2/interfaces/message_format.hpp"

#include <array>
#include <charconv>
#include <cmath>
#include <cstdlib>
#include <stdexcept>
#include <string_view>

namespace vtt::ros2 {
namespace {

// The length of the UTF-8 sequence starting with `lead`, 0 for a byte that cannot start one.
std::size_t utf8_length(unsigned char lead) {
  if (lead < 0x80) return 1;
  if ((lead & 0xE0U) == 0xC0U) return 2;
  if ((lead & 0xF0U) == 0xE0U) return 3;
  if ((lead & 0xF8U) == 0xF0U) return 4;
  return 0;
}

// Valid UTF-8 without control characters: what PyYAML (allow_unicode, as ros2 topic echo
// dumps) writes as is.
bool printable_utf8(std::string_view s) {
  for (std::size_t i = 0; i < s.size();) {
    const auto lead = static_cast<unsigned char>(s[i]);
    const std::size_t n = utf8_length(lead);
    if (lead < 0x20 || lead == 0x7f || n == 0 || i + n > s.size()) {
      return false;
    }
    for (std::size_t k = 1; k < n; ++k) {
      if ((static_cast<unsigned char>(s[i + k]) & 0xC0U) != 0x80U) {
        return false;
      }
    }
    i += n;
  }
  return true;
}

// A string yaml.dump would leave unquoted: no indicator at the start, no ": " or " #", no
// surrounding blanks, printable UTF-8, and not readable as another YAML type.
bool plain_yaml_scalar(std::string_view s) {
  if (s.empty() || s.front() == ' ' || s.back() == ' ') {
    return false;
  }
  static constexpr std::string_view kIndicators = "-?:,[]{}#&*!|>'\"%@`";
  if (kIndicators.find(s.front()) != std::string_view::npos) {
    return false;
  }
  if (!printable_utf8(s)) {
    return false;
  }
  if (s.find(": ") != std::string_view::npos || s.find(" #") != std::string_view::npos ||
      s.back() == ':') {
    return false;
  }
  static constexpr std::array<std::string_view, 22> kReserved = {
      "true", "false", "True", "False", "TRUE", "FALSE", "yes", "no",   "Yes",  "No",   "YES",
      "NO",   "on",    "off",  "On",    "Off",  "ON",    "OFF", "null", "Null", "NULL", "~"};
  for (const auto r : kReserved) {
    if (s == r) {
      return false;
    }
  }
  // Anything strtod reads whole (numbers, ".inf", ...) would come back as a number.
  const std::string copy(s);
  char* end = nullptr;
  std::strtod(copy.c_str(), &end);
  return end != copy.c_str() + copy.size() && copy != ".inf" && copy != ".nan";
}

std::string yaml_string(std::string_view s) {
  if (plain_yaml_scalar(s)) {
    return std::string(s);
  }
  std::string out;
  if (printable_utf8(s)) {  // single quotes, '' for a quote
    out = "'";
    for (const char c : s) {
      out += c == '\'' ? std::string("''") : std::string(1, c);
    }
    return out + "'";
  }
  static constexpr char kHex[] = "0123456789ABCDEF";
  out = "\"";
  for (const char c : s) {
    const auto u = static_cast<unsigned char>(c);
    if (c == '"' || c == '\\') {
      out += '\\';
      out += c;
    } else if (c == '\n') {
      out += "\\n";
    } else if (u < 0x20 || u >= 0x7f) {  // not valid UTF-8 text: show the bytes
      out += "\\x";
      out += kHex[u >> 4U];
      out += kHex[u & 0xFU];
    } else {
      out += c;
    }
  }
  return out + "\"";
}

std::string yaml_float(double v) {
  if (std::isnan(v)) {
    return ".nan";
  }
  if (std::isinf(v)) {
    return v > 0 ? ".inf" : "-.inf";
  }
  std::string r = python_float_repr(v);
  // PyYAML's represent_float: an exponent without a dot gets ".0" so it reads back as a float.
  if (r.find('.') == std::string::npos && r.find('e') != std::string::npos) {
    r.insert(r.find('e'), ".0");
  }
  return r;
}

std::string scalar_yaml(const DynamicValue& v) {
  return std::visit(
      [](const auto& x) -> std::string {
        using T = std::decay_t<decltype(x)>;
        if constexpr (std::is_same_v<T, bool>) {
          return x ? "true" : "false";
        } else if constexpr (std::is_same_v<T, std::int64_t> || std::is_same_v<T, std::uint64_t>) {
          return std::to_string(x);
        } else if constexpr (std::is_same_v<T, double>) {
          return yaml_float(x);
        } else if constexpr (std::is_same_v<T, std::string>) {
          return yaml_string(x);
        } else {
          throw std::logic_error("not a scalar");
        }
      },
      v.value);
}

bool is_struct(const DynamicValue& v) { return std::holds_alternative<DynamicStruct>(v.value); }
bool is_array(const DynamicValue& v) { return std::holds_alternative<DynamicArray>(v.value); }

void append_yaml(std::string& out, const DynamicStruct& fields, const std::string& indent,
                 bool first_inline);

// One sequence: "- item" lines at `indent` (PyYAML does not indent sequences inside maps).
void append_yaml_array(std::string& out, const DynamicArray& items, const std::string& indent) {
  for (const auto& item : items) {
    out += indent + "-";
    if (is_struct(item)) {
      const auto& fields = std::get<DynamicStruct>(item.value);
      if (fields.names.empty()) {
        out += " {}\n";
      } else {
        out += " ";
        append_yaml(out, fields, indent + "  ", true);
      }
    } else if (is_array(item)) {
      out += "\n";
      append_yaml_array(out, std::get<DynamicArray>(item.value), indent + "  ");
    } else {
      out += " " + scalar_yaml(item) + "\n";
    }
  }
}

void append_yaml(std::string& out, const DynamicStruct& fields, const std::string& indent,
                 bool first_inline) {
  for (std::size_t i = 0; i < fields.names.size(); ++i) {
    const DynamicValue& value = fields.values[i];
    out += (i == 0 && first_inline) ? "" : indent;
    out += fields.names[i] + ":";
    if (is_struct(value)) {
      out += "\n";
      append_yaml(out, std::get<DynamicStruct>(value.value), indent + "  ", false);
    } else if (is_array(value)) {
      const auto& items = std::get<DynamicArray>(value.value);
      if (items.empty()) {
        out += " []\n";
      } else {
        out += "\n";
        append_yaml_array(out, items, indent);
      }
    } else {
      out += " " + scalar_yaml(value) + "\n";
    }
  }
}

void append_json_string(std::string& out, std::string_view s) {
  static constexpr char kHex[] = "0123456789abcdef";
  out += '"';
  for (const char c : s) {
    const auto u = static_cast<unsigned char>(c);
    if (c == '"' || c == '\\') {
      out += '\\';
      out += c;
    } else if (u < 0x20) {
      out += "\\u00";
      out += kHex[u >> 4U];
      out += kHex[u & 0xFU];
    } else {
      out += c;
    }
  }
  out += '"';
}

void append_json(std::string& out, const DynamicValue& v) {
  std::visit(
      [&out](const auto& x) {
        using T = std::decay_t<decltype(x)>;
        if constexpr (std::is_same_v<T, bool>) {
          out += x ? "true" : "false";
        } else if constexpr (std::is_same_v<T, std::int64_t> || std::is_same_v<T, std::uint64_t>) {
          out += std::to_string(x);
        } else if constexpr (std::is_same_v<T, double>) {
          if (std::isnan(x)) {
            out += "\"nan\"";
          } else if (std::isinf(x)) {
            out += x > 0 ? "\"inf\"" : "\"-inf\"";
          } else {
            std::array<char, 32> buf{};
            const auto r = std::to_chars(buf.data(), buf.data() + buf.size(), x);
            out.append(buf.data(), r.ptr);
          }
        } else if constexpr (std::is_same_v<T, std::string>) {
          append_json_string(out, x);
        } else if constexpr (std::is_same_v<T, DynamicArray>) {
          out += '[';
          for (std::size_t i = 0; i < x.size(); ++i) {
            out += i == 0 ? "" : ",";
            append_json(out, x[i]);
          }
          out += ']';
        } else {
          out += '{';
          for (std::size_t i = 0; i < x.names.size(); ++i) {
            out += i == 0 ? "" : ",";
            append_json_string(out, x.names[i]);
            out += ':';
            append_json(out, x.values[i]);
          }
          out += '}';
        }
      },
      v.value);
}

}  // namespace

std::string python_float_repr(double value) {
  if (std::isnan(value)) {
    return "nan";
  }
  if (std::isinf(value)) {
    return value > 0 ? "inf" : "-inf";
  }
  // Shortest round-trip digits (what Python's repr uses), then Python's layout: fixed notation
  // for decimal exponents -4 <= e < 16, otherwise d[.ddd]e+XX with at least two exponent digits.
  std::array<char, 40> buf{};
  const auto r =
      std::to_chars(buf.data(), buf.data() + buf.size(), value, std::chars_format::scientific);
  const std::string sci(buf.data(), r.ptr);
  const auto e_at = sci.find('e');
  std::string mantissa = sci.substr(0, e_at);
  const int exponent = std::stoi(sci.substr(e_at + 1));
  std::string sign;
  if (mantissa.front() == '-') {
    sign = "-";
    mantissa.erase(0, 1);
  }
  std::string digits = mantissa.substr(0, 1) + (mantissa.size() > 2 ? mantissa.substr(2) : "");
  if (exponent < -4 || exponent >= 16) {
    std::string out = sign + digits.substr(0, 1);
    if (digits.size() > 1) {
      out += "." + digits.substr(1);
    }
    const int magnitude = std::abs(exponent);
    out += exponent < 0 ? "e-" : "e+";
    out += (magnitude < 10 ? "0" : "") + std::to_string(magnitude);
    return out;
  }
  if (exponent < 0) {
    return sign + "0." + std::string(static_cast<std::size_t>(-exponent) - 1, '0') + digits;
  }
  const auto int_digits = static_cast<std::size_t>(exponent) + 1;
  if (digits.size() <= int_digits) {
    return sign + digits + std::string(int_digits - digits.size(), '0') + ".0";
  }
  return sign + digits.substr(0, int_digits) + "." + digits.substr(int_digits);
}

std::string to_yaml(const DynamicValue& value) {
  std::string out;
  if (is_struct(value)) {
    append_yaml(out, std::get<DynamicStruct>(value.value), "", false);
  } else if (is_array(value)) {
    append_yaml_array(out, std::get<DynamicArray>(value.value), "");
  } else {
    out = scalar_yaml(value) + "\n";
  }
  return out;
}

std::string to_json(const DynamicValue& value) {
  std::string out;
  append_json(out, value);
  return out;
}

}  // namespace vtt::ros2
