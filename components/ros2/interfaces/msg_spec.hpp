#pragma once
/// A parsed .msg definition: the fields (and constants) of one ROS 2 message type, with types
/// resolved as rosidl_adapter does (char -> uint8, byte -> octet, bare names -> same package).
#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

namespace vtt::ros2 {

/// The primitive types of the .msg language; kNested is a message type.
enum class Primitive {
  kBool,
  kByte,
  kChar,
  kFloat32,
  kFloat64,
  kInt8,
  kUint8,
  kInt16,
  kUint16,
  kInt32,
  kUint32,
  kInt64,
  kUint64,
  kString,
  kWString,
  kNested,
};

enum class ArrayKind { kNone, kFixed, kBounded, kUnbounded };

struct FieldType {
  Primitive primitive = Primitive::kNested;
  std::string nested_type;         ///< "pkg/msg/Type" when primitive == kNested
  std::uint32_t string_bound = 0;  ///< string<=N: N; 0 = unbounded
  ArrayKind array = ArrayKind::kNone;
  std::uint32_t array_size = 0;  ///< T[N]: N, T[<=N]: N
};

struct Field {
  std::string name;
  FieldType type;
  std::string default_value;  ///< as written, "" when none
};

struct Constant {
  FieldType type;
  std::string name;
  std::string value;  ///< as written
};

struct MsgSpec {
  std::string type;  ///< "pkg/msg/Type"
  std::vector<Field> fields;
  std::vector<Constant> constants;
};

/// Parses the .msg `text` of `type` ("pkg/msg/Type"). A message without fields gets rosidl's
/// placeholder `uint8 structure_needs_at_least_one_member`. Throws std::invalid_argument with
/// "type:line: what" for a line it cannot read.
MsgSpec parse_msg(std::string_view type, std::string_view text);

/// The .msg name of a primitive ("float64", "string", ...).
std::string_view to_string(Primitive primitive);

}  // namespace vtt::ros2
