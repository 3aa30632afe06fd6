#include "tools/dds_probe/type_probe.hpp"

#include <optional>
#include <stdexcept>

#include "dds/transport/message_types.hpp"

namespace vtt::probe {

bool TypeProbe::satisfied() const {
  if (options_.wait_incompatible) return incompatible_.load() > 0;
  if (options_.role == Role::kWriter) return true;
  return accepted_.load() >= options_.count && rejected_.load() >= options_.rejects &&
         misses_after_complete_.load() >= options_.deadline_misses &&
         (!options_.wait_liveliness_lost || not_alive_.load() > 0);
}

void TypeProbe::print_summary() const {
  log_.line("summary " + type_ + " accepted=" + std::to_string(accepted_.load()) + " rejected=" +
            std::to_string(rejected_.load()) + " mismatched=" + std::to_string(mismatches_.load()));
}

dds::WriterEvents TypeProbe::writer_events() {
  dds::WriterEvents e;
  e.matched = [this](const dds::MatchedStatus& s) {
    if (s.current_count > 0) ever_matched_ = true;
    log("matched", "current=" + std::to_string(s.current_count));
  };
  e.deadline_missed = [this](const dds::CountStatus& s) {
    log("event", "offered_deadline_missed total=" + std::to_string(s.total_count));
  };
  e.incompatible_qos = [this](const dds::IncompatibleQosStatus& s) {
    ++incompatible_;
    log("event", "incompatible_qos policy=" + s.policy + " total=" + std::to_string(s.total_count));
  };
  e.liveliness_lost = [this](const dds::CountStatus& s) {
    log("event", "liveliness_lost total=" + std::to_string(s.total_count));
  };
  e.error = [this](const std::string& what) { log("event", "error what=" + what); };
  return e;
}

dds::ReaderEvents TypeProbe::reader_events() {
  dds::ReaderEvents e;
  e.matched = [this](const dds::MatchedStatus& s) {
    if (s.current_count > 0) ever_matched_ = true;
    log("matched", "current=" + std::to_string(s.current_count));
  };
  e.deadline_missed = [this](const dds::CountStatus& s) {
    if (accepted_.load() >= options_.count) ++misses_after_complete_;
    log("event", "deadline_missed total=" + std::to_string(s.total_count));
  };
  e.incompatible_qos = [this](const dds::IncompatibleQosStatus& s) {
    ++incompatible_;
    log("event", "incompatible_qos policy=" + s.policy + " total=" + std::to_string(s.total_count));
  };
  e.liveliness_changed = [this](const dds::LivelinessChangedStatus& s) {
    if (s.not_alive_count > 0) ++not_alive_;
    log("event", "liveliness alive=" + std::to_string(s.alive_count) +
                     " not_alive=" + std::to_string(s.not_alive_count));
  };
  e.sample_lost = [this](const dds::CountStatus& s) {
    log("event", "sample_lost total=" + std::to_string(s.total_count));
  };
  e.rejected = [this](const dds::RejectedSample& s) {
    ++rejected_;
    log("event", "rejected total=" + std::to_string(s.total_count) + " reason=" + s.reason);
  };
  e.error = [this](const std::string& what) { log("event", "error what=" + what); };
  return e;
}

namespace {

template <class T>
T expected_sample(int index, const ProbeOptions& options) {
  if constexpr (std::is_same_v<T, msg::Tube>) {
    if (options.large_boxes > 0) return make_large_tube(index, options.large_boxes);
  }
  return make_sample<T>(index);
}

template <class T>
class TypedProbe final : public TypeProbe {
 public:
  TypedProbe(std::string type, dds::Participant& participant, const dds::QosProfile& qos,
             const ProbeOptions& options, ProbeLog& log)
      : TypeProbe(std::move(type), options, log) {
    const std::string topic = options.topic + "/" + type_;
    if (options.role == Role::kWriter) {
      writer_.emplace(participant.create_writer<T>(topic, qos, writer_events()));
      this->log("ready",
                "topic=" + writer_->dds_topic() + " guid=" + dds::to_string(writer_->guid()));
    } else {
      reader_.emplace(participant.create_reader<T>(
          topic, qos, [this](const T& sample, const dds::SampleInfo&) { check(sample); },
          reader_events()));
      this->log("ready",
                "topic=" + reader_->dds_topic() + " guid=" + dds::to_string(reader_->guid()));
    }
  }
  ~TypedProbe() override {
    // Endpoints first: their callbacks use the counters of this object.
    writer_.reset();
    reader_.reset();
  }
  TypedProbe(const TypedProbe&) = delete;
  TypedProbe& operator=(const TypedProbe&) = delete;

  void write(int index) override {
    T sample = expected_sample<T>(index, options_);
    const auto spoil = static_cast<std::size_t>(index) - 1;
    const bool spoiled =
        index >= 1 && spoil < options_.corrupt.size() && corrupt(sample, options_.corrupt[spoil]);
    writer_->write(sample);
    log("wrote", "index=" + std::to_string(index) + (spoiled ? " spoiled" : ""));
  }
  std::int32_t matched_count() const override {
    return writer_ ? writer_->matched_count() : reader_->matched_count();
  }

 private:
  // Finds which deterministic sample arrived; starting after the last one found keeps it cheap.
  void check(const T& sample) {
    for (int k = 0; k < options_.max_index; ++k) {
      const int index = (next_hint_ + k) % options_.max_index;
      if (expected_sample<T>(index, options_) == sample) {
        next_hint_ = index + 1;
        ++accepted_;
        log("sample", "index=" + std::to_string(index));
        return;
      }
    }
    ++accepted_;
    ++mismatches_;
    log("sample", "nomatch");
  }

  std::optional<dds::Writer<T>> writer_;
  std::optional<dds::Reader<T>> reader_;
  int next_hint_ = 0;  // only touched by this reader's callbacks, which never overlap
};

}  // namespace

std::unique_ptr<TypeProbe> make_type_probe(const std::string& type, dds::Participant& participant,
                                           const dds::QosProfile& qos, const ProbeOptions& options,
                                           ProbeLog& log) {
// NOLINTBEGIN(bugprone-macro-parentheses): T is a type in template arguments
#define VTT_PROBE_TYPE(T)                                                         \
  if (type == std::string_view(msg::MessageTraits<T>::kRosName)                   \
                  .substr(msg::MessageTraits<T>::kRosName.rfind('/') + 1)) {      \
    return std::make_unique<TypedProbe<T>>(type, participant, qos, options, log); \
  }
  VTT_DDS_FOR_EACH_MESSAGE_TYPE(VTT_PROBE_TYPE)
#undef VTT_PROBE_TYPE
  // NOLINTEND(bugprone-macro-parentheses)
  throw std::invalid_argument("unknown type '" + type + "' (see --help)");
}

}  // namespace vtt::probe
