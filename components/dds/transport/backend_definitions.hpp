#pragma once
/// The definitions of backend.hpp's entry points, in terms of a backend's own types. Only a
/// backend's *_endpoints.cpp includes this: it specialises BackendTypes for its vendor, then
/// explicitly instantiates make_backend_participant and BackendEndpoints for that vendor.
#include <memory>
#include <utility>

#include "dds/transport/backend.hpp"

namespace vtt::dds::detail {

/// A backend's implementation types, all of them taking their own backend's participant:
/// `Participant` (a ParticipantPort, made from ParticipantOptions), `Writer<T>` (a WriterPort<T>,
/// made from participant, EndpointSpec, WriterEvents) and `Reader<T>` (a ReaderPort, made from
/// participant, EndpointSpec, SampleCallback<T>, ReaderEvents).
template <class ParticipantImpl, template <class> class WriterImpl,
          template <class> class ReaderImpl>
struct BackendTypeSet {
  using Participant = ParticipantImpl;
  template <class T>
  using Writer = WriterImpl<T>;
  template <class T>
  using Reader = ReaderImpl<T>;
};

/// Vendor V's BackendTypeSet; specialised by that vendor's backend library only.
template <Vendor V>
struct BackendTypes;

template <Vendor V>
std::shared_ptr<ParticipantPort> make_backend_participant(const ParticipantOptions& options) {
  return std::make_shared<typename BackendTypes<V>::Participant>(options);
}

template <Vendor V, class T>
std::unique_ptr<WriterPort<T>> BackendEndpoints<V, T>::make_writer(
    const std::shared_ptr<ParticipantPort>& participant, const EndpointSpec& spec,
    WriterEvents events) {
  using Types = BackendTypes<V>;
  // The downcast is safe by the precondition: the participant came from this backend.
  return std::make_unique<typename Types::template Writer<T>>(
      std::static_pointer_cast<typename Types::Participant>(participant), spec, std::move(events));
}

template <Vendor V, class T>
std::unique_ptr<ReaderPort> BackendEndpoints<V, T>::make_reader(
    const std::shared_ptr<ParticipantPort>& participant, const EndpointSpec& spec,
    SampleCallback<T> on_sample, ReaderEvents events) {
  using Types = BackendTypes<V>;
  return std::make_unique<typename Types::template Reader<T>>(
      std::static_pointer_cast<typename Types::Participant>(participant), spec,
      std::move(on_sample), std::move(events));
}

}  // namespace vtt::dds::detail
