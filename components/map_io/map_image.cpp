#include "map_io/map_image.hpp"

#include <cairo.h>

#include <cctype>
#include <cstddef>
#include <cstdint>
#include <cstring>
#include <fstream>
#include <limits>
#include <memory>
#include <string>
#include <vector>

#include "config/config_error.hpp"

namespace vtt::map_io {

namespace {

using config::ConfigError;
using config::SourceLocation;
using map::GrayImage;

[[noreturn]] void fail(const std::filesystem::path& path, int line, const std::string& what) {
  throw ConfigError(SourceLocation{path.string(), line, 0}, "", what);
}

// A cursor over a PGM file's bytes that counts lines (for P2 errors) and skips '#' comments.
class PgmReader {
 public:
  PgmReader(const std::filesystem::path& path, const std::vector<unsigned char>& bytes)
      : path_(path), bytes_(bytes) {}

  int line() const { return line_; }
  std::size_t position() const { return pos_; }

  void skip_space_and_comments() {
    while (pos_ < bytes_.size()) {
      const unsigned char c = bytes_[pos_];
      if (c == '#') {
        while (pos_ < bytes_.size() && bytes_[pos_] != '\n') ++pos_;
      } else if (std::isspace(c) != 0) {
        if (c == '\n') ++line_;
        ++pos_;
      } else {
        return;
      }
    }
  }

  // A decimal integer token in [lo, hi]; `what` names it in errors.
  long number(const char* what, long lo, long hi) {
    skip_space_and_comments();
    if (pos_ >= bytes_.size()) fail(path_, line_, std::string("truncated: ") + what + " missing");
    long value = 0;
    const std::size_t start = pos_;
    while (pos_ < bytes_.size() && std::isdigit(bytes_[pos_]) != 0) {
      value = value * 10 + (bytes_[pos_] - '0');
      if (value > hi) break;
      ++pos_;
    }
    if (pos_ == start || value < lo || value > hi ||
        (pos_ < bytes_.size() && std::isspace(bytes_[pos_]) == 0 && bytes_[pos_] != '#')) {
      fail(path_, line_,
           std::string("bad ") + what + " '" + token_at(start) + "' (expected an integer in [" +
               std::to_string(lo) + ", " + std::to_string(hi) + "])");
    }
    return value;
  }

  // The single whitespace byte that ends a P5 header.
  void header_end() {
    if (pos_ >= bytes_.size() || std::isspace(bytes_[pos_]) == 0) {
      fail(path_, line_, "truncated: no pixel data after the header");
    }
    ++pos_;
  }

 private:
  std::string token_at(std::size_t start) const {
    std::string t;
    for (std::size_t k = start; k < bytes_.size() && t.size() < 20; ++k) {
      if (std::isspace(bytes_[k]) != 0) break;
      t += static_cast<char>(bytes_[k]);
    }
    return t;
  }

  const std::filesystem::path& path_;
  const std::vector<unsigned char>& bytes_;
  std::size_t pos_ = 2;  // after the magic number
  int line_ = 1;
};

// Largest side and pixel count accepted (a header must not make us allocate gigabytes).
constexpr long kMaxSide = 1L << 16;
constexpr std::size_t kMaxPixels = std::size_t{1} << 28;

GrayImage read_pgm(const std::filesystem::path& path, const std::vector<unsigned char>& bytes) {
  const bool plain = bytes[1] == '2';
  PgmReader in(path, bytes);
  GrayImage image;
  image.width = static_cast<int>(in.number("width", 1, kMaxSide));
  image.height = static_cast<int>(in.number("height", 1, kMaxSide));
  if (static_cast<std::size_t>(image.width) * static_cast<std::size_t>(image.height) > kMaxPixels) {
    fail(path, in.line(),
         std::to_string(image.width) + " x " + std::to_string(image.height) +
             " pixels: larger than the " + std::to_string(kMaxPixels) + " supported");
  }
  const long maxval = in.number("maxval", 1, 65535);
  if (maxval != 255) {
    fail(path, in.line(),
         "maxval " + std::to_string(maxval) +
             " is not supported (only 255: map_server's scaling of other depths is "
             "GraphicsMagick's and is not reproduced)");
  }
  const std::size_t count =
      static_cast<std::size_t>(image.width) * static_cast<std::size_t>(image.height);
  image.gray.resize(count);
  if (plain) {
    for (std::size_t k = 0; k < count; ++k) {
      image.gray[k] = static_cast<std::uint8_t>(in.number("pixel value", 0, maxval));
    }
    return image;
  }
  in.header_end();
  const std::size_t available = bytes.size() - in.position();
  if (available < count) {
    fail(path, 0,
         "truncated pixel data: " + std::to_string(image.width) + " x " +
             std::to_string(image.height) + " needs " + std::to_string(count) + " bytes, " +
             std::to_string(available) + " present");
  }
  std::memcpy(image.gray.data(), bytes.data() + in.position(), count);
  return image;
}

struct SurfaceDeleter {
  void operator()(cairo_surface_t* s) const { cairo_surface_destroy(s); }
};

// cairo's PNG reader pulls the bytes through this.
struct PngSource {
  const std::vector<unsigned char>* bytes;
  std::size_t position;
};

cairo_status_t read_png_bytes(void* closure, unsigned char* data, unsigned int length) {
  auto* source = static_cast<PngSource*>(closure);
  if (source->bytes->size() - source->position < length) return CAIRO_STATUS_READ_ERROR;
  std::memcpy(data, source->bytes->data() + source->position, length);
  source->position += length;
  return CAIRO_STATUS_SUCCESS;
}

GrayImage read_png(const std::filesystem::path& path, const std::vector<unsigned char>& bytes) {
  // The IHDR chunk (bytes 16..23: width, height, big-endian) is checked before cairo allocates.
  const auto be32 = [&bytes](std::size_t at) {
    return (std::size_t{bytes[at]} << 24) | (std::size_t{bytes[at + 1]} << 16) |
           (std::size_t{bytes[at + 2]} << 8) | std::size_t{bytes[at + 3]};
  };
  if (bytes.size() >= 24 && be32(16) * be32(20) > kMaxPixels) {
    fail(path, 0,
         std::to_string(be32(16)) + " x " + std::to_string(be32(20)) + " pixels: larger than the " +
             std::to_string(kMaxPixels) + " supported");
  }
  PngSource source{&bytes, 0};
  const std::unique_ptr<cairo_surface_t, SurfaceDeleter> surface(
      cairo_image_surface_create_from_png_stream(read_png_bytes, &source));
  const cairo_status_t status = cairo_surface_status(surface.get());
  if (status != CAIRO_STATUS_SUCCESS) {
    fail(path, 0, std::string("cannot decode PNG: ") + cairo_status_to_string(status));
  }
  const cairo_format_t format = cairo_image_surface_get_format(surface.get());
  if (format != CAIRO_FORMAT_RGB24 && format != CAIRO_FORMAT_ARGB32) {
    fail(path, 0,
         "PNG decoded to an unsupported pixel format (cairo format " +
             std::to_string(static_cast<int>(format)) + ")");
  }
  cairo_surface_flush(surface.get());
  GrayImage image;
  image.width = cairo_image_surface_get_width(surface.get());
  image.height = cairo_image_surface_get_height(surface.get());
  const int stride = cairo_image_surface_get_stride(surface.get());
  const unsigned char* data = cairo_image_surface_get_data(surface.get());
  const bool has_alpha = format == CAIRO_FORMAT_ARGB32;
  const std::size_t count =
      static_cast<std::size_t>(image.width) * static_cast<std::size_t>(image.height);
  image.gray.resize(count);
  if (has_alpha) image.alpha.resize(count);
  for (int y = 0; y < image.height; ++y) {
    const auto* row =
        reinterpret_cast<const std::uint32_t*>(data + static_cast<std::ptrdiff_t>(y) * stride);
    for (int x = 0; x < image.width; ++x) {
      const std::uint32_t p = row[x];  // native-endian 0xAARRGGBB, premultiplied
      const auto a = static_cast<std::uint8_t>(has_alpha ? (p >> 24) & 0xFF : 0xFF);
      const auto r = static_cast<std::uint8_t>((p >> 16) & 0xFF);
      const auto g = static_cast<std::uint8_t>((p >> 8) & 0xFF);
      const auto b = static_cast<std::uint8_t>(p & 0xFF);
      const std::size_t k = static_cast<std::size_t>(y) * static_cast<std::size_t>(image.width) +
                            static_cast<std::size_t>(x);
      if (a == 255 && (r != g || g != b)) {
        fail(path, 0,
             "pixel (" + std::to_string(x) + ", " + std::to_string(y) +
                 ") is not gray (R G B = " + std::to_string(r) + " " + std::to_string(g) + " " +
                 std::to_string(b) + "): colour maps are not supported");
      }
      image.gray[k] = g;  // translucent pixels: premultiplied, only their alpha is used
      if (has_alpha) image.alpha[k] = a;
    }
  }
  return image;
}

}  // namespace

map::GrayImage decode_map_image(const std::vector<unsigned char>& bytes,
                                const std::filesystem::path& path) {
  if (bytes.size() >= 2 && bytes[0] == 'P' && (bytes[1] == '5' || bytes[1] == '2')) {
    return read_pgm(path, bytes);
  }
  static constexpr unsigned char kPng[8] = {0x89, 'P', 'N', 'G', '\r', '\n', 0x1A, '\n'};
  if (bytes.size() >= 8 && std::memcmp(bytes.data(), kPng, 8) == 0) return read_png(path, bytes);
  fail(path, 0, "unsupported image format (supported: PGM P5 and P2 with maxval 255, PNG)");
}

map::GrayImage read_map_image(const std::filesystem::path& path) {
  std::ifstream file(path, std::ios::binary | std::ios::ate);
  if (!file) fail(path, 0, "cannot open the map image");
  const std::streamoff size = file.tellg();
  if (size < 0) fail(path, 0, "cannot read the map image");
  std::vector<unsigned char> bytes(static_cast<std::size_t>(size));
  file.seekg(0);
  if (!file.read(reinterpret_cast<char*>(bytes.data()), size)) {
    fail(path, 0, "cannot read the map image");
  }
  return decode_map_image(bytes, path);
}

}  // namespace vtt::map_io
