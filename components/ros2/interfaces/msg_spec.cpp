// A .msg parser covering the grammar of ROS 2 interface files (rosidl_adapter's msg parser):
//   TYPE NAME [DEFAULT]       field, TYPE = prim | string<=N | pkg/Type | Type, with [] [N] [<=N]
//   TYPE NAME=VALUE           constant
// Comments start at '#' outside quotes.
#include "ros2/interfaces/msg_spec.hpp"

#include <array>
#include <cctype>
#include <charconv>
#include <stdexcept>
#include <utility>

#include "ros2/interfaces/message_definitions.hpp"

namespace vtt::ros2 {
namespace {

constexpr std::array<std::pair<std::string_view, Primitive>, 15> kPrimitiveNames{{
    {"bool", Primitive::kBool},
    {"byte", Primitive::kByte},
    {"char", Primitive::kChar},
    {"float32", Primitive::kFloat32},
    {"float64", Primitive::kFloat64},
    {"int8", Primitive::kInt8},
    {"uint8", Primitive::kUint8},
    {"int16", Primitive::kInt16},
    {"uint16", Primitive::kUint16},
    {"int32", Primitive::kInt32},
    {"uint32", Primitive::kUint32},
    {"int64", Primitive::kInt64},
    {"uint64", Primitive::kUint64},
    {"string", Primitive::kString},
    {"wstring", Primitive::kWString},
}};

class LineError : public std::invalid_argument {
 public:
  using std::invalid_argument::invalid_argument;
};

std::string_view trim(std::string_view s) {
  while (!s.empty() && std::isspace(static_cast<unsigned char>(s.front())) != 0) {
    s.remove_prefix(1);
  }
  while (!s.empty() && std::isspace(static_cast<unsigned char>(s.back())) != 0) {
    s.remove_suffix(1);
  }
  return s;
}

// The line without its comment; '#' inside single or double quotes is kept.
std::string_view strip_comment(std::string_view line) {
  char quote = 0;
  for (std::size_t i = 0; i < line.size(); ++i) {
    const char c = line[i];
    if (quote != 0) {
      quote = c == quote ? 0 : quote;
    } else if (c == '"' || c == '\'') {
      quote = c;
    } else if (c == '#') {
      return line.substr(0, i);
    }
  }
  return line;
}

std::uint32_t parse_bound(std::string_view digits, std::string_view what) {
  std::uint32_t value = 0;
  const auto [end, ec] = std::from_chars(digits.data(), digits.data() + digits.size(), value);
  if (ec != std::errc() || end != digits.data() + digits.size() || value == 0) {
    throw LineError("bad " + std::string(what) + " '" + std::string(digits) + "'");
  }
  return value;
}

// "float64[<=3]" etc. -> FieldType; `package` qualifies bare message names.
FieldType parse_type(std::string_view text, std::string_view package) {
  FieldType type;
  if (const auto open = text.find('['); open != std::string_view::npos) {
    if (text.back() != ']') {
      throw LineError("bad array type '" + std::string(text) + "'");
    }
    const std::string_view inside = text.substr(open + 1, text.size() - open - 2);
    if (inside.empty()) {
      type.array = ArrayKind::kUnbounded;
    } else if (inside.starts_with("<=")) {
      type.array = ArrayKind::kBounded;
      type.array_size = parse_bound(inside.substr(2), "sequence bound");
    } else {
      type.array = ArrayKind::kFixed;
      type.array_size = parse_bound(inside, "array size");
    }
    text = text.substr(0, open);
  }
  std::string_view base = text;
  if (const auto bound = text.find("<="); bound != std::string_view::npos) {
    base = text.substr(0, bound);
    if (base != "string" && base != "wstring") {
      throw LineError("only strings take a bound: '" + std::string(text) + "'");
    }
    type.string_bound = parse_bound(text.substr(bound + 2), "string bound");
  }
  for (const auto& [name, primitive] : kPrimitiveNames) {
    if (base == name) {
      type.primitive = primitive;
      return type;
    }
  }
  try {
    type.nested_type = normalize_type_name(base, package);
  } catch (const std::invalid_argument& e) {
    throw LineError(e.what());
  }
  return type;
}

void parse_line(std::string_view line, std::string_view package, MsgSpec& spec) {
  const auto space = line.find_first_of(" \t");
  if (space == std::string_view::npos) {
    throw LineError("expected 'TYPE NAME', got '" + std::string(line) + "'");
  }
  const FieldType type = parse_type(line.substr(0, space), package);
  const std::string_view rest = trim(line.substr(space));
  const std::string_view name = rest.substr(0, rest.find_first_of(" \t="));
  const std::string_view after = trim(rest.substr(name.size()));
  if (name.empty()) {
    throw LineError("missing name in '" + std::string(line) + "'");
  }
  if (after.starts_with('=')) {  // NAME=VALUE: a constant (a default never starts with '=')
    spec.constants.push_back({type, std::string(name), std::string(trim(after.substr(1)))});
    return;
  }
  Field field{std::string(name), type, std::string(after)};
  spec.fields.push_back(std::move(field));
}

}  // namespace

MsgSpec parse_msg(std::string_view type, std::string_view text) {
  MsgSpec spec;
  spec.type = normalize_type_name(type);
  const std::string package = spec.type.substr(0, spec.type.find('/'));
  int line_number = 0;
  while (!text.empty()) {
    ++line_number;
    const auto newline = text.find('\n');
    const std::string_view raw = text.substr(0, newline);
    text = newline == std::string_view::npos ? std::string_view{} : text.substr(newline + 1);
    const std::string_view line = trim(strip_comment(raw));
    if (line.empty()) {
      continue;
    }
    try {
      parse_line(line, package, spec);
    } catch (const LineError& e) {
      throw std::invalid_argument(spec.type + ":" + std::to_string(line_number) + ": " + e.what());
    }
  }
  if (spec.fields.empty()) {
    FieldType placeholder;
    placeholder.primitive = Primitive::kUint8;
    spec.fields.push_back({"structure_needs_at_least_one_member", placeholder, {}});
  }
  return spec;
}

std::string_view to_string(Primitive primitive) {
  for (const auto& [name, value] : kPrimitiveNames) {
    if (value == primitive) {
      return name;
    }
  }
  return "nested";
}

}  // namespace vtt::ros2
