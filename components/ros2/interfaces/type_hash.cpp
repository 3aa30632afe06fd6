// The type description JSON of rosidl_generator_type_description (calculate_type_hash):
//   json.dumps({"type_description": T, "referenced_type_descriptions": [R...]},
//              separators=(", ", ": "), ensure_ascii=True, sort_keys=False)
// with T = {"type_name": ..., "fields": [{"name": ..., "type": {"type_id": ..., "capacity": ...,
// "string_capacity": ..., "nested_type_name": ...}}]} and default values removed.
#include "ros2/interfaces/type_hash.hpp"

#include <set>
#include <stdexcept>
#include <string>
#include <vector>

#include "ros2/interfaces/sha256.hpp"

namespace vtt::ros2 {
namespace {

// type_description_interfaces/msg/FieldType: the scalar ids; arrays add 48, bounded sequences
// 96, unbounded sequences 144.
std::uint8_t scalar_type_id(const FieldType& type) {
  switch (type.primitive) {
    case Primitive::kNested:
      return 1;
    case Primitive::kInt8:
      return 2;
    case Primitive::kUint8:
    case Primitive::kChar:  // .msg char is uint8 in IDL (rosidl_adapter)
      return 3;
    case Primitive::kInt16:
      return 4;
    case Primitive::kUint16:
      return 5;
    case Primitive::kInt32:
      return 6;
    case Primitive::kUint32:
      return 7;
    case Primitive::kInt64:
      return 8;
    case Primitive::kUint64:
      return 9;
    case Primitive::kFloat32:
      return 10;
    case Primitive::kFloat64:
      return 11;
    case Primitive::kBool:
      return 15;
    case Primitive::kByte:
      return 16;  // .msg byte is IDL octet
    case Primitive::kString:
      return type.string_bound > 0 ? 21 : 17;
    case Primitive::kWString:
      return type.string_bound > 0 ? 22 : 18;
  }
  throw std::logic_error("unhandled primitive");
}

// Names here are ROS identifiers and type names (ASCII, no quotes or backslashes), but escape
// anyway so the JSON stays what Python's json.dumps(ensure_ascii=True) would write.
void append_json_string(std::string& out, std::string_view s) {
  static constexpr char kHex[] = "0123456789abcdef";
  out.push_back('"');
  for (const char c : s) {
    const auto u = static_cast<unsigned char>(c);
    if (c == '"' || c == '\\') {
      out.push_back('\\');
      out.push_back(c);
    } else if (u < 0x20 || u >= 0x7f) {
      out += "\\u00";
      out.push_back(kHex[u >> 4U]);
      out.push_back(kHex[u & 0x0fU]);
    } else {
      out.push_back(c);
    }
  }
  out.push_back('"');
}

void append_individual_description(std::string& out, const MsgSpec& spec) {
  out += "{\"type_name\": ";
  append_json_string(out, spec.type);
  out += ", \"fields\": [";
  for (std::size_t i = 0; i < spec.fields.size(); ++i) {
    const Field& field = spec.fields[i];
    const FieldType& type = field.type;
    const bool has_capacity = type.array == ArrayKind::kFixed || type.array == ArrayKind::kBounded;
    out += i == 0 ? "" : ", ";
    out += "{\"name\": ";
    append_json_string(out, field.name);
    out += ", \"type\": {\"type_id\": " + std::to_string(field_type_id(type));
    out += ", \"capacity\": " + std::to_string(has_capacity ? type.array_size : 0);
    out += ", \"string_capacity\": " + std::to_string(type.string_bound);
    out += ", \"nested_type_name\": ";
    append_json_string(out, type.primitive == Primitive::kNested ? type.nested_type : "");
    out += "}}";
  }
  out += "]}";
}

// Every type reachable from `spec`'s fields, sorted by name (std::set order = Python sorted()).
std::set<std::string> referenced_types(const MsgSpec& spec, const TypeRegistry& registry) {
  std::set<std::string> seen;
  std::vector<const MsgSpec*> queue{&spec};
  while (!queue.empty()) {
    const MsgSpec* current = queue.back();
    queue.pop_back();
    for (const auto& field : current->fields) {
      if (field.type.primitive == Primitive::kNested &&
          seen.insert(field.type.nested_type).second) {
        queue.push_back(&registry.spec(field.type.nested_type));
      }
    }
  }
  return seen;
}

}  // namespace

std::uint8_t field_type_id(const FieldType& type) {
  const std::uint8_t scalar = scalar_type_id(type);
  switch (type.array) {
    case ArrayKind::kNone:
      return scalar;
    case ArrayKind::kFixed:
      return static_cast<std::uint8_t>(scalar + 48);
    case ArrayKind::kBounded:
      return static_cast<std::uint8_t>(scalar + 96);
    case ArrayKind::kUnbounded:
      return static_cast<std::uint8_t>(scalar + 144);
  }
  throw std::logic_error("unhandled array kind");
}

std::string type_description_json(std::string_view type, const TypeRegistry& registry) {
  const MsgSpec& spec = registry.spec(type);
  std::string out = "{\"type_description\": ";
  append_individual_description(out, spec);
  out += ", \"referenced_type_descriptions\": [";
  bool first = true;
  for (const auto& name : referenced_types(spec, registry)) {
    out += first ? "" : ", ";
    first = false;
    append_individual_description(out, registry.spec(name));
  }
  out += "]}";
  return out;
}

std::string type_hash(std::string_view type, const TypeRegistry& registry) {
  return "RIHS01_" + sha256_hex(type_description_json(type, registry));
}

std::string endpoint_user_data(std::string_view type, const TypeRegistry& registry) {
  return "typehash=" + type_hash(type, registry) + ";";
}

}  // namespace vtt::ros2
