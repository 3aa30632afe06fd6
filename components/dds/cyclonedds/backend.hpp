#pragma once
/// Entry points of the Cyclone DDS backend, free of Cyclone DDS headers (used by the vendor-neutral
/// factory in dds/transport). Writer/reader factories are instantiated for every type of
/// dds/transport/message_types.hpp in cyclonedds_endpoints.cpp.
#include <memory>

#include "dds/transport/participant_options.hpp"
#include "dds/transport/ports.hpp"

namespace vtt::dds::cyclonedds {

/// Throws std::runtime_error naming the domain and configuration file on failure.
std::shared_ptr<detail::ParticipantPort> make_participant(const ParticipantOptions& options);

/// `participant` must come from make_participant above.
template <class T>
std::unique_ptr<detail::WriterPort<T>> make_writer(
    const std::shared_ptr<detail::ParticipantPort>& participant, const detail::EndpointSpec& spec,
    WriterEvents events);

template <class T>
std::unique_ptr<detail::ReaderPort> make_reader(
    const std::shared_ptr<detail::ParticipantPort>& participant, const detail::EndpointSpec& spec,
    detail::SampleCallback<T> on_sample, ReaderEvents events);

}  // namespace vtt::dds::cyclonedds
