#include "demo_monitor/run_record.hpp"

#include <charconv>

namespace vtt::demo {

std::optional<std::string> status_value(const msg::DiagnosticStatus& s, std::string_view key) {
  for (const msg::KeyValue& kv : s.values) {
    if (kv.key == key) return kv.value;
  }
  return std::nullopt;
}

std::uint64_t status_count(const msg::DiagnosticStatus& s, std::string_view key,
                           std::uint64_t fallback) {
  const std::optional<std::string> v = status_value(s, key);
  if (!v) return fallback;
  std::uint64_t n = 0;
  const auto [end, ec] = std::from_chars(v->data(), v->data() + v->size(), n);
  return ec == std::errc() && end == v->data() + v->size() ? n : fallback;
}

}  // namespace vtt::demo
