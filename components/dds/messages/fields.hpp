#pragma once
/// Walking a message's fields generically: every generated message struct T has
/// T::for_each_field(m, visit), which calls visit("name", m.name) for each field in wire order.
#include <array>
#include <cstddef>
#include <string_view>
#include <vector>

namespace vtt::msg {

/// A generated message struct (dds/messages/standard.hpp, vtt_msgs.hpp).
template <class T>
concept Message = requires(T& m) {
  T::for_each_field(m, [](std::string_view, auto&) {});
};

template <class T>
inline constexpr bool kIsVector = false;
template <class T>
inline constexpr bool kIsVector<std::vector<T>> = true;

template <class T>
inline constexpr bool kIsArray = false;
template <class T, std::size_t N>
inline constexpr bool kIsArray<std::array<T, N>> = true;

}  // namespace vtt::msg
