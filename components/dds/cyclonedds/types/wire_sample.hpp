#pragma once
/// RAII owner of one Cyclone wire sample: frees the contents allocated by to_wire() (or by
/// dds_take into a caller-provided sample) when it goes out of scope.
#include <dds/dds.h>

#include "dds/cyclonedds/types/wire.hpp"

namespace vtt::dds::cyclonedds {

template <class T>
class WireSample {
 public:
  using Wire = typename TypeSupport<T>::Wire;

  WireSample() = default;
  /// Converts `message` into a freshly allocated wire sample.
  explicit WireSample(const T& message) { TypeSupport<T>::to_wire(message, wire_); }
  WireSample(const WireSample&) = delete;
  WireSample& operator=(const WireSample&) = delete;
  WireSample(WireSample&&) = delete;
  WireSample& operator=(WireSample&&) = delete;
  ~WireSample() { dds_sample_free(&wire_, TypeSupport<T>::descriptor(), DDS_FREE_CONTENTS); }

  Wire& get() { return wire_; }
  const Wire& get() const { return wire_; }

 private:
  Wire wire_{};
};

}  // namespace vtt::dds::cyclonedds
