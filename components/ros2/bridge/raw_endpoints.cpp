#include "ros2/bridge/raw_endpoints.hpp"

#include <algorithm>
#include <optional>
#include <stdexcept>
#include <type_traits>
#include <utility>

#include "dds/transport/cdr.hpp"
#include "dds/transport/message_types.hpp"

namespace vtt::ros2 {

struct RawWriter::Port {
  virtual ~Port() = default;
  virtual void write(std::span<const std::uint8_t> cdr) = 0;
  virtual dds::Guid guid() const = 0;
  virtual std::int32_t matched_count() const = 0;
};

namespace {

// One encoding whatever the participant's vendor, so a recording does not depend on it: Fast
// DDS's, without the tail padding Cyclone adds (as rosbag2 records an rmw_fastrtps publisher).
constexpr dds::Vendor kEncoding = dds::Vendor::kFastDds;

template <class T>
struct TypedWriter final : RawWriter::Port {
  TypedWriter(dds::Participant& p, std::string_view topic, const dds::QosProfile& qos,
              dds::TopicNaming naming)
      : writer(p.create_writer<T>(topic, qos, {}, naming)) {}
  void write(std::span<const std::uint8_t> cdr) override {
    writer.write(dds::deserialize<T>(cdr, kEncoding));
  }
  dds::Guid guid() const override { return writer.guid(); }
  std::int32_t matched_count() const override { return writer.matched_count(); }
  dds::Writer<T> writer;
};

// Calls visit(std::type_identity<T>{}) for the transport type whose ROS name is `ros_type`;
// false when there is none.
template <class Visit>
bool visit_type(std::string_view ros_type, Visit visit) {
  bool found = false;
#define VTT_RAW_VISIT(T)                                       \
  if (!found && ros_type == msg::MessageTraits<T>::kRosName) { \
    found = true;                                              \
    visit(std::type_identity<T>{});                            \
  }
  VTT_DDS_FOR_EACH_MESSAGE_TYPE(VTT_RAW_VISIT)
#undef VTT_RAW_VISIT
  return found;
}

[[noreturn]] void unsupported(std::string_view ros_type) {
  std::string known;
  for (const auto& t : raw_types()) {
    known += (known.empty() ? "" : ", ") + t;
  }
  throw std::invalid_argument("message type '" + std::string(ros_type) +
                              "' is not one vtt carries (known: " + known + ")");
}

dds::AnyReader make_reader(dds::Participant& participant, std::string_view topic,
                           std::string_view ros_type, const dds::QosProfile& qos,
                           RawSampleCallback on_sample, dds::TopicNaming naming) {
  std::optional<dds::AnyReader> reader;
  visit_type(ros_type, [&]<class T>(std::type_identity<T>) {
    reader.emplace(participant.create_reader<T>(
        topic, qos,
        [cb = std::move(on_sample)](const T& sample, const dds::SampleInfo& info) {
          cb(dds::serialize(sample, kEncoding), info);
        },
        {}, naming));
  });
  if (!reader) {
    unsupported(ros_type);
  }
  return std::move(*reader);
}

}  // namespace

std::vector<std::string> raw_types() {
  std::vector<std::string> out;
#define VTT_RAW_NAME(T) out.emplace_back(msg::MessageTraits<T>::kRosName);
  VTT_DDS_FOR_EACH_MESSAGE_TYPE(VTT_RAW_NAME)
#undef VTT_RAW_NAME
  std::sort(out.begin(), out.end());
  return out;
}

bool is_raw_type(std::string_view ros_type) {
  return visit_type(ros_type, [](auto /*type*/) {});
}

RawReader::RawReader(dds::Participant& participant, std::string_view topic,
                     std::string_view ros_type, const dds::QosProfile& qos,
                     RawSampleCallback on_sample, dds::TopicNaming naming)
    : reader_(make_reader(participant, topic, ros_type, qos, std::move(on_sample), naming)) {}

RawWriter::RawWriter(dds::Participant& participant, std::string_view topic,
                     std::string_view ros_type, const dds::QosProfile& qos,
                     dds::TopicNaming naming) {
  const bool known = visit_type(ros_type, [&]<class T>(std::type_identity<T>) {
    port_ = std::make_unique<TypedWriter<T>>(participant, topic, qos, naming);
  });
  if (!known) {
    unsupported(ros_type);
  }
}

RawWriter::~RawWriter() = default;
RawWriter::RawWriter(RawWriter&&) noexcept = default;
RawWriter& RawWriter::operator=(RawWriter&&) noexcept = default;
void RawWriter::write(std::span<const std::uint8_t> cdr) { port_->write(cdr); }
dds::Guid RawWriter::guid() const { return port_->guid(); }
std::int32_t RawWriter::matched_count() const { return port_->matched_count(); }

}  // namespace vtt::ros2
