#pragma once
// Collects bytes read from a child's pipe and hands out whole lines only, so that lines of
// different children never interleave mid-line on the launcher's output.

#include <cstddef>
#include <functional>
#include <string>
#include <string_view>

namespace vtt::launch {

/// Splits a byte stream into lines. A line longer than `max_line` bytes is handed out in
/// pieces of `max_line` bytes (so a child that never writes '\n' cannot grow memory forever).
class LineBuffer {
 public:
  using LineSink = std::function<void(std::string_view line)>;  ///< line without '\n'

  /// Precondition: max_line > 0.
  explicit LineBuffer(size_t max_line = kDefaultMaxLine) : max_line_(max_line) {}

  /// Appends `data` and calls `sink` for every line completed by it.
  void feed(std::string_view data, const LineSink& sink);
  /// Hands out what is left (a last line without '\n'), if anything; for end of stream.
  void flush(const LineSink& sink);
  /// Bytes waiting for their '\n'.
  [[nodiscard]] size_t pending() const { return partial_.size(); }

  static constexpr size_t kDefaultMaxLine = size_t{64} * 1024;

 private:
  size_t max_line_;
  std::string partial_;
};

}  // namespace vtt::launch
