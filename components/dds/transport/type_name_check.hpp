#pragma once
/// A DDS type-name mismatch fails silently on the wire (the endpoints just never match), so
/// both backends check the generated type's name against MessageTraits<T>::kDdsName up front.
#include <string_view>

namespace vtt::dds::detail {

/// Throws std::logic_error naming both names when they differ.
void require_type_name(std::string_view vendor, std::string_view generated,
                       std::string_view expected);

}  // namespace vtt::dds::detail
