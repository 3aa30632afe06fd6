#include "dds/transport/guid.hpp"

namespace vtt::dds {

std::string to_string(const Guid& guid) {
  static constexpr char kHex[] = "0123456789abcdef";
  std::string out;
  out.reserve(guid.size() * 3);
  for (std::size_t i = 0; i < guid.size(); ++i) {
    if (i != 0) out.push_back('.');
    out.push_back(kHex[guid[i] >> 4U]);
    out.push_back(kHex[guid[i] & 0xfU]);
  }
  return out;
}

}  // namespace vtt::dds
