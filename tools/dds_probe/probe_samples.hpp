#pragma once
/// Deterministic test samples for the DDS probe and the transport tests: make_sample<T>(i) sets
/// every field of T (no field keeps its default), different for each i, with awkward values
/// (negative and subnormal numbers, infinities where allowed, UTF-8 and empty strings,
/// empty and long sequences), so that a conversion that drops or alters any field shows up as
/// a mismatch. All samples pass vtt::msg::validate().
#include <cstddef>
#include <string>
#include <string_view>

#include "dds/messages/standard.hpp"
#include "dds/messages/vtt_msgs.hpp"

namespace vtt::probe {

template <class T>
T make_sample(int index);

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
