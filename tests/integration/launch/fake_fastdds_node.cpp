// A stand-in Fast DDS node for the launcher's shared-memory clean-up test: it creates one
// DomainParticipant (default transports, so UDP and shared memory) and waits to be killed.

#include <unistd.h>

#include <cstdio>
#include <cstdlib>
#include <fastdds/dds/domain/DomainParticipantFactory.hpp>
#include <string>

int main(int argc, char** argv) {
  if (argc < 2 || std::string(argv[1]) == "--help") {
    std::puts("usage: vtt_fake_fastdds_node DOMAIN_ID   (prints 'ready', then waits for a signal)");
    return argc < 2 ? 2 : 0;
  }
  const int domain = std::atoi(argv[1]);
  using eprosima::fastdds::dds::DomainParticipantFactory;
  // The factory owns the participant; this process is only ever ended by a signal.
  auto* participant = DomainParticipantFactory::get_instance()->create_participant(
      static_cast<eprosima::fastdds::dds::DomainId_t>(domain),
      eprosima::fastdds::dds::PARTICIPANT_QOS_DEFAULT);
  if (participant == nullptr) {
    std::fprintf(stderr, "cannot create a participant on domain %d\n", domain);
    return 1;
  }
  std::printf("ready\n");
  std::fflush(stdout);
  for (;;) {
    ::pause();
  }
}
