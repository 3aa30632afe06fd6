// Writes the seed corpus of vtt_fuzz_messages: the interop samples of every message type,
// serialized as Fast DDS sends them, each prefixed with the type byte message_fuzzer.cpp reads.
//   vtt_fuzz_write_message_seeds DIR
#include <cstdint>
#include <cstdio>
#include <fstream>
#include <string>
#include <vector>

#include "dds/fastdds/types/cdr.hpp"
#include "interop/sample_values.hpp"

namespace {

std::string g_dir;

// `type` is the index of the type in message_fuzzer.cpp's kChecks.
template <class T>
void write(std::uint8_t type, const char* name, int k, const T& message) {
  const std::vector<std::uint8_t> payload = vtt::dds::fastdds::serialize(message);
  std::ofstream out(g_dir + "/" + name + "_" + std::to_string(k), std::ios::binary);
  out.put(static_cast<char>(type));
  out.write(reinterpret_cast<const char*>(payload.data()),
            static_cast<std::streamsize>(payload.size()));
}

}  // namespace

int main(int argc, char** argv) {
  if (argc != 2 || std::string(argv[1]) == "--help" || std::string(argv[1]) == "-h") {
    std::puts("usage: vtt_fuzz_write_message_seeds DIR   (writes one seed per type and sample)");
    return argc == 2 ? 0 : 2;
  }
  g_dir = argv[1];
  namespace t = vtt::test;
  for (int k = 0; k < 3; ++k) {
    write(0, "tube", k, t::tube(k));
    write(1, "state_enclosure", k, t::state_enclosure(k));
    write(2, "command", k, t::command(k));
    write(3, "state_stamped", k, t::state_stamped(k));
    write(4, "pose_stamped", k, t::pose_stamped(k));
    write(5, "twist", k, t::twist(k));
    write(6, "twist_stamped", k, t::twist_stamped(k));
    write(7, "path", k, t::path(k));
    write(8, "marker_array", k, t::marker_array(k));
    write(9, "diagnostic_array", k, t::diagnostic_array(k));
    write(10, "participant_entities_info", k, t::participant_entities_info(k));
  }
  return 0;
}
