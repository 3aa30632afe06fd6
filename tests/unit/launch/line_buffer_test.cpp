#include "launch/line_buffer.hpp"

#include <gtest/gtest.h>

#include <string>
#include <vector>

namespace vtt::launch {
namespace {

struct Collect {
  std::vector<std::string> lines;
  LineBuffer::LineSink sink() {
    return [this](std::string_view l) { lines.emplace_back(l); };
  }
};

TEST(LineBuffer, HandsOutOnlyWholeLinesWhateverTheChunking) {
  const std::string stream = "alpha\nbeta gamma\n\ndelta\n";
  // Every split of the stream into two chunks gives the same lines.
  for (size_t cut = 0; cut <= stream.size(); ++cut) {
    Collect c;
    LineBuffer b;
    b.feed(std::string_view(stream).substr(0, cut), c.sink());
    b.feed(std::string_view(stream).substr(cut), c.sink());
    EXPECT_EQ(c.lines, (std::vector<std::string>{"alpha", "beta gamma", "", "delta"})) << cut;
    EXPECT_EQ(b.pending(), 0U);
  }
}

TEST(LineBuffer, ByteByByte) {
  Collect c;
  LineBuffer b;
  for (const char ch : std::string("ab\ncd\n")) {
    b.feed(std::string_view(&ch, 1), c.sink());
  }
  EXPECT_EQ(c.lines, (std::vector<std::string>{"ab", "cd"}));
}

TEST(LineBuffer, PartialLineWaitsThenFlushes) {
  Collect c;
  LineBuffer b;
  b.feed("no newline yet", c.sink());
  EXPECT_TRUE(c.lines.empty());
  EXPECT_EQ(b.pending(), 14U);
  b.flush(c.sink());
  EXPECT_EQ(c.lines, (std::vector<std::string>{"no newline yet"}));
  b.flush(c.sink());
  EXPECT_EQ(c.lines.size(), 1U);  // nothing left to flush
}

TEST(LineBuffer, OverlongLinesComeInPiecesOfMaxLine) {
  Collect c;
  LineBuffer b(4);
  b.feed("abcdefghij\nxy", c.sink());
  EXPECT_EQ(c.lines, (std::vector<std::string>{"abcd", "efgh", "ij"}));
  EXPECT_EQ(b.pending(), 2U);
  b.feed("zw\n", c.sink());
  EXPECT_EQ(c.lines.back(), "xyzw");
}

}  // namespace
}  // namespace vtt::launch
