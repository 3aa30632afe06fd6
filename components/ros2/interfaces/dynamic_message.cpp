// XCDR1 (plain CDR, little endian) decoding driven by .msg specs. Alignment is relative to the
// byte after the encapsulation header, primitives align to their size (8 for 64-bit types),
// strings and sequences carry a uint32 length, fixed arrays none, @final structs no header.
#include "ros2/interfaces/dynamic_message.hpp"

#include <bit>
#include <cstring>
#include <stdexcept>

namespace vtt::ros2 {
namespace {

class CdrDecoder {
 public:
  CdrDecoder(std::span<const std::uint8_t> body, const TypeRegistry& registry)
      : body_(body), registry_(registry) {}

  DynamicValue message(const MsgSpec& spec, const std::string& path) {
    DynamicStruct fields;
    fields.names.reserve(spec.fields.size());
    fields.values.reserve(spec.fields.size());
    for (const auto& field : spec.fields) {
      const std::string child = path.empty() ? field.name : path + "." + field.name;
      fields.names.push_back(field.name);
      fields.values.push_back(this->field(field.type, child));
    }
    return {std::move(fields)};
  }

 private:
  DynamicValue field(const FieldType& type, const std::string& path) {
    if (type.array == ArrayKind::kNone) {
      return element(type, path);
    }
    std::uint64_t count = type.array_size;
    if (type.array != ArrayKind::kFixed) {
      count = read<std::uint32_t>(path);
      if (type.array == ArrayKind::kBounded && count > type.array_size) {
        fail(path, "sequence of " + std::to_string(count) + " exceeds its bound " +
                       std::to_string(type.array_size));
      }
      if (count > body_.size() - offset_) {  // every element takes at least one byte
        fail(path, "sequence of " + std::to_string(count) + " elements in " +
                       std::to_string(body_.size() - offset_) + " remaining bytes");
      }
    }
    DynamicArray items;
    items.reserve(static_cast<std::size_t>(count));
    for (std::uint64_t i = 0; i < count; ++i) {
      items.push_back(element(type, path + "[" + std::to_string(i) + "]"));
    }
    return {std::move(items)};
  }

  DynamicValue element(const FieldType& type, const std::string& path) {
    switch (type.primitive) {
      case Primitive::kBool:
        return {read<std::uint8_t>(path) != 0};
      case Primitive::kByte:
      case Primitive::kChar:
      case Primitive::kUint8:
        return {std::uint64_t{read<std::uint8_t>(path)}};
      case Primitive::kInt8:
        return {std::int64_t{read<std::int8_t>(path)}};
      case Primitive::kInt16:
        return {std::int64_t{read<std::int16_t>(path)}};
      case Primitive::kUint16:
        return {std::uint64_t{read<std::uint16_t>(path)}};
      case Primitive::kInt32:
        return {std::int64_t{read<std::int32_t>(path)}};
      case Primitive::kUint32:
        return {std::uint64_t{read<std::uint32_t>(path)}};
      case Primitive::kInt64:
        return {read<std::int64_t>(path)};
      case Primitive::kUint64:
        return {read<std::uint64_t>(path)};
      case Primitive::kFloat32:
        return {static_cast<double>(read<float>(path))};
      case Primitive::kFloat64:
        return {read<double>(path)};
      case Primitive::kString:
        return {string(type, path)};
      case Primitive::kWString:
        fail(path, "wstring is not supported");
      case Primitive::kNested:
        return message(registry_.spec(type.nested_type), path);
    }
    fail(path, "unhandled type");
  }

  std::string string(const FieldType& type, const std::string& path) {
    const auto length = read<std::uint32_t>(path);
    if (length == 0 || length > body_.size() - offset_) {
      fail(path, "string length " + std::to_string(length) + " with " +
                     std::to_string(body_.size() - offset_) + " bytes left");
    }
    const auto* chars = reinterpret_cast<const char*>(body_.data() + offset_);
    if (chars[length - 1] != '\0') {
      fail(path, "string is not NUL-terminated");
    }
    if (type.string_bound > 0 && length - 1 > type.string_bound) {
      fail(path, "string of " + std::to_string(length - 1) + " exceeds its bound " +
                     std::to_string(type.string_bound));
    }
    offset_ += length;
    return {chars, length - 1};
  }

  template <class T>
  T read(const std::string& path) {
    offset_ = (offset_ + sizeof(T) - 1) / sizeof(T) * sizeof(T);
    if (offset_ + sizeof(T) > body_.size()) {
      fail(path, "truncated (needs " + std::to_string(sizeof(T)) + " bytes)");
    }
    T value;
    std::memcpy(&value, body_.data() + offset_, sizeof(T));  // host is little endian (checked)
    offset_ += sizeof(T);
    return value;
  }

  [[noreturn]] void fail(const std::string& path, const std::string& what) const {
    throw std::runtime_error("CDR payload: " + (path.empty() ? std::string("<root>") : path) +
                             " at byte " + std::to_string(offset_ + 4) + ": " + what);
  }

  std::span<const std::uint8_t> body_;
  const TypeRegistry& registry_;
  std::size_t offset_ = 0;
};

static_assert(std::endian::native == std::endian::little, "decoder assumes a little-endian host");

}  // namespace

DynamicValue decode_cdr(std::string_view type, std::span<const std::uint8_t> payload,
                        const TypeRegistry& registry) {
  const MsgSpec& spec = registry.spec(type);
  if (payload.size() < 4) {
    throw std::runtime_error("CDR payload of " + std::to_string(payload.size()) +
                             " bytes has no encapsulation header");
  }
  if (payload[0] != 0x00 || payload[1] != 0x01) {
    throw std::runtime_error("CDR payload: encapsulation " + std::to_string(payload[0]) + " " +
                             std::to_string(payload[1]) +
                             " is not little-endian XCDR1 (00 01), the only one ROS 2 sends");
  }
  return CdrDecoder(payload.subspan(4), registry).message(spec, "");
}

}  // namespace vtt::ros2
