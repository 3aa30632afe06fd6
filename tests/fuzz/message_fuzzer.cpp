// libFuzzer target: CDR bytes as a DDS reader receives them -> each message type the transport
// carries (Fast DDS's generated decoder, the one our readers run) -> validate().
//
// Input: byte 0 picks the type (modulo the number of types), the rest is the payload with its
// 4-byte encapsulation header. What must hold for every input:
//  - decoding either succeeds or throws std::runtime_error (what the reader turns into a dropped
//    sample); any other exception escapes and libFuzzer reports it;
//  - validate() returns, and a problem it reports names a field;
//  - a decoded message re-encodes, and decoding that gives the same bytes again (a sample that
//    passes the reader but cannot be forwarded, recorded or echoed would be a bug);
//  - a message that passes validate() survives the round trip unchanged (it has no NaN, so ==
//    is meaningful), so what the method sees is exactly what was on the wire.
//  - when Cyclone's decoder (the other vendor's readers) accepts the same bytes too, both
//    decoders saw the same message (compared as Fast DDS re-encodes it, so NaN compares equal):
//    in a mixed-vendor system a reader on one vendor must not see another tube or command than
//    a reader on the other. One accepting what the other rejects is allowed (a dropped sample).
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <span>
#include <stdexcept>
#include <string>
#include <type_traits>
#include <vector>

#include "dds/cyclonedds/types/cdr.hpp"
#include "dds/fastdds/types/cdr.hpp"
#include "dds/messages/traits.hpp"

namespace {

using Bytes = std::vector<std::uint8_t>;

[[noreturn]] void violated(const char* type, const std::string& what) {
  std::fprintf(stderr, "message_fuzzer: %s: %s\n", type, what.c_str());
  std::abort();
}

/// The vtt types have a semantic validate(); the standard ones pass anything (NaN included).
template <class T>
constexpr bool kValidated =
    std::is_same_v<T, vtt::msg::Tube> || std::is_same_v<T, vtt::msg::StateEnclosure> ||
    std::is_same_v<T, vtt::msg::Command> || std::is_same_v<T, vtt::msg::StateStamped>;

template <class T>
void check(std::span<const std::uint8_t> payload) {
  namespace wire = vtt::dds::fastdds;
  const char* type = vtt::msg::MessageTraits<T>::kRosName.data();
  T message;
  try {
    message = wire::deserialize<T>(payload);
  } catch (const std::runtime_error&) {
    return;  // rejected: the reader drops the sample
  }
  const std::optional<std::string> problem = vtt::msg::validate(message);
  if (problem && problem->find(':') == std::string::npos) {
    violated(type, "validate() problem names no field: " + *problem);
  }
  Bytes first;
  try {
    first = wire::serialize(message);
  } catch (const std::exception& e) {
    // Strings with a NUL or longer than their bound cannot be re-sent; validate() must say so.
    if (kValidated<T> && !problem) {
      violated(type, std::string("valid sample does not re-encode: ") + e.what());
    }
    return;
  }
  const T again = wire::deserialize<T>(first);
  if (wire::serialize(again) != first) violated(type, "re-encoding is not stable");
  if (kValidated<T> && !problem && !(again == message)) {
    violated(type, "valid sample changed in a round trip");
  }
  T other;
  try {
    other = vtt::dds::cyclonedds::deserialize<T>(payload);
  } catch (const std::runtime_error&) {
    return;  // Cyclone's readers drop it
  }
  Bytes other_bytes;
  try {
    other_bytes = wire::serialize(other);
  } catch (const std::exception& e) {
    violated(type, std::string("Cyclone decodes what Fast DDS cannot encode: ") + e.what());
  }
  if (other_bytes != first) violated(type, "Fast DDS and Cyclone decode different messages");
}

using Check = void (*)(std::span<const std::uint8_t>);
namespace msg = vtt::msg;
// Every topic type, from the one list the transport instantiates from.
// NOLINTBEGIN(bugprone-macro-parentheses): T is a type in template arguments
#define VTT_FUZZ_CHECK(T) check<T>,
constexpr Check kChecks[] = {VTT_DDS_FOR_EACH_MESSAGE_TYPE(VTT_FUZZ_CHECK)};
#undef VTT_FUZZ_CHECK
// NOLINTEND(bugprone-macro-parentheses)

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  if (size == 0) return 0;
  constexpr std::size_t kTypes = sizeof kChecks / sizeof kChecks[0];
  kChecks[data[0] % kTypes](std::span<const std::uint8_t>(data + 1, size - 1));
  return 0;
}
