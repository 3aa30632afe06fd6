#pragma once
/// The entry points of the two backend libraries (vtt::dds_fastdds, vtt::dds_cyclonedds), free
/// of vendor headers: what Participant and endpoint_factory.cpp call, the backend chosen by its
/// Vendor. Each backend library defines them for its own vendor from backend_definitions.hpp and
/// instantiates them for every type of message_types.hpp (fastdds/fastdds_endpoints.cpp,
/// cyclonedds/cyclonedds_endpoints.cpp); any other use fails to link.
#include <memory>

#include "dds/transport/participant_options.hpp"
#include "dds/transport/ports.hpp"
#include "dds/transport/vendor.hpp"

namespace vtt::dds::detail {

/// The participant of vendor V's backend. Throws std::runtime_error naming the domain and
/// configuration file on failure.
template <Vendor V>
std::shared_ptr<ParticipantPort> make_backend_participant(const ParticipantOptions& options);

/// Vendor V's writer and reader of T. `participant` must come from make_backend_participant<V>.
template <Vendor V, class T>
struct BackendEndpoints {
  static std::unique_ptr<WriterPort<T>> make_writer(
      const std::shared_ptr<ParticipantPort>& participant, const EndpointSpec& spec,
      WriterEvents events);
  static std::unique_ptr<ReaderPort> make_reader(
      const std::shared_ptr<ParticipantPort>& participant, const EndpointSpec& spec,
      SampleCallback<T> on_sample, ReaderEvents events);
};

}  // namespace vtt::dds::detail
