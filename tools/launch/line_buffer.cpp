#include "launch/line_buffer.hpp"

namespace vtt::launch {

void LineBuffer::feed(std::string_view data, const LineSink& sink) {
  while (!data.empty()) {
    const size_t nl = data.find('\n');
    const size_t room = max_line_ - partial_.size();
    if (nl != std::string_view::npos && nl <= room) {
      partial_.append(data.substr(0, nl));
      sink(partial_);
      partial_.clear();
      data.remove_prefix(nl + 1);
      continue;
    }
    if (data.size() < room) {
      partial_.append(data);
      return;
    }
    // The line is longer than max_line_: hand out a full piece and go on.
    partial_.append(data.substr(0, room));
    sink(partial_);
    partial_.clear();
    data.remove_prefix(room);
  }
}

void LineBuffer::flush(const LineSink& sink) {
  if (!partial_.empty()) {
    sink(partial_);
    partial_.clear();
  }
}

}  // namespace vtt::launch
