#pragma once
/// Deterministic test samples for the DDS probe and the transport tests: make_sample<T>(i) sets
/// every field of T, different for each i, with awkward values (negative and subnormal numbers,
/// infinities where allowed, UTF-8 and empty strings, empty and longer sequences), so that a
/// conversion that drops or alters any field shows up as a mismatch. All samples pass
/// vtt::msg::validate(). A new message type gets its sample from its fields, with no code here.
#include <cstddef>
#include <cstdint>
#include <string>
#include <string_view>
#include <type_traits>

#include "dds/messages/fields.hpp"
#include "dds/messages/standard.hpp"
#include "dds/messages/vtt_msgs.hpp"

namespace vtt::probe {

namespace detail {

/// A double that uses the whole mantissa and depends on (i, k), subnormal part included.
inline double sample_value(int i, int k) {
  return (i + 1) * 1.0 / 3.0 - k * 0.7071067811865476 + 1e-310 * k;
}

/// Sets `field` (the k-th value drawn for sample i; k advances per value): numbers from
/// sample_value or i and k, strings empty now and then and UTF-8 otherwise, sequences of 0 to 3
/// elements, nested messages field by field.
template <class T>
void fill_sample(std::string_view name, T& field, int i, int& k) {
  ++k;
  if constexpr (std::is_same_v<T, bool>) {
    field = (i + k) % 2 == 1;
  } else if constexpr (std::is_floating_point_v<T>) {
    field = static_cast<T>(sample_value(i, k));
  } else if constexpr (std::is_integral_v<T>) {
    const std::int64_t magnitude = std::int64_t{i} * 37 + std::int64_t{k} * 11 + 1;
    field = static_cast<T>(std::is_signed_v<T> && k % 2 == 0 ? -magnitude : magnitude);
  } else if constexpr (std::is_same_v<T, std::string>) {
    field = (i + k) % 5 == 0
                ? std::string()
                : std::string(name) + "_" + std::to_string(i) + "_\xc3\xa9\xe2\x82\xac";
  } else if constexpr (msg::kIsVector<T>) {
    field.resize(static_cast<std::size_t>((i + k) % 4));
    for (auto& element : field) fill_sample(name, element, i, k);
  } else if constexpr (msg::kIsArray<T>) {
    for (auto& element : field) fill_sample(name, element, i, k);
  } else {
    static_assert(msg::Message<T>, "a field type the sample filler does not know");
    T::for_each_field(field, [&](std::string_view n, auto& f) { fill_sample(n, f, i, k); });
  }
}

}  // namespace detail

/// The generic sample: every field set as detail::fill_sample says. Types whose validation has
/// rules (intervals, time chains, log levels) have hand-made samples instead (below).
template <class T>
T make_sample(int index) {
  T m;
  int k = 0;
  detail::fill_sample("", m, index, k);
  return m;
}
template <>
msg::Log make_sample(int index);
template <>
msg::Tube make_sample(int index);
template <>
msg::StateEnclosure make_sample(int index);
template <>
msg::Command make_sample(int index);
template <>
msg::StateStamped make_sample(int index);
template <>
msg::OccupancyGrid make_sample(int index);

/// A tube with `boxes` boxes (valid time chain), for large-sample tests (~128 bytes per box).
msg::Tube make_large_tube(int index, std::size_t boxes);

/// How a writer spoils a sample to exercise edge validation.
enum class Corruption { kNone, kNan, kInvertedInterval };

/// Applies `corruption` to a Tube, StateEnclosure or Command (other types are left unchanged;
/// returns false for them). Afterwards vtt::msg::validate() rejects the sample.
template <class T>
bool corrupt(T& sample, Corruption corruption);

Corruption parse_corruption(std::string_view text);  ///< "none" | "nan" | "inverted"

}  // namespace vtt::probe
