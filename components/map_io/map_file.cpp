#include "map_io/map_file.hpp"

#include <algorithm>
#include <optional>
#include <string>
#include <vector>

#include "config/scalar_text.hpp"
#include "config/yaml_loader.hpp"
#include "map_io/map_image.hpp"

namespace vtt::map_io {

namespace {

using config::ConfigNode;
using config::Rounding;

// The decimal's enclosure [largest double <= it, smallest double >= it].
Interval decimal_enclosure(const ConfigNode& node) {
  (void)node.as_double();  // shape, syntax, finiteness: the usual errors
  const std::string text = node.as_string();
  const std::optional<double> lo = config::parse_real(text, Rounding::kDown);
  const std::optional<double> hi = config::parse_real(text, Rounding::kUp);
  if (!lo || !hi) node.fail("number " + text + " is out of the range of a double");
  return {*lo, *hi};
}

bool read_negate(const ConfigNode& node) {
  if (node.is_plain_scalar() &&
      config::classify_plain_scalar(node.as_string()) == config::ScalarKind::kInteger) {
    return node.as_int64() != 0;
  }
  return node.as_bool();
}

map::GridGeometry read_geometry(const ConfigNode& root) {
  map::GridGeometry g;
  const ConfigNode resolution = root.at("resolution");
  g.resolution = decimal_enclosure(resolution);
  if (!(g.resolution.lower() > 0.0)) resolution.fail("expected a resolution > 0 [m/cell]");
  const ConfigNode origin = root.at("origin");
  if (!origin.is_sequence() || origin.size() != 3) {
    origin.fail("expected [x, y, yaw] (3 numbers), got " + origin.describe());
  }
  g.origin_x = decimal_enclosure(origin.at(std::size_t{0}));
  g.origin_y = decimal_enclosure(origin.at(std::size_t{1}));
  g.origin_yaw = origin.at(std::size_t{2}).as_double();
  return g;
}

map::OccupancyRule read_rule(const ConfigNode& root) {
  map::OccupancyRule rule;
  rule.negate = read_negate(root.at("negate"));
  rule.occupied_thresh = root.required_in_range("occupied_thresh", 0.0, 1.0);
  rule.free_thresh = root.required_in_range("free_thresh", 0.0, 1.0);
  if (const std::optional<ConfigNode> mode = root.find("mode")) {
    if (!map::parse_map_mode(mode->as_string(), rule.mode)) {
      mode->fail("unknown mode " + mode->describe() + " (expected trinary, scale or raw)");
    }
  }
  return rule;
}

}  // namespace

MapFile map_from(const ConfigNode& root, const std::filesystem::path& base_dir) {
  if (!root.is_map()) root.fail("expected a map file (a mapping with image, resolution, ...)");
  root.expect_only(
      {"image", "resolution", "origin", "negate", "occupied_thresh", "free_thresh", "mode"});
  const ConfigNode image = root.at("image");
  const std::string image_name = image.as_string();
  if (image_name.empty()) image.fail("the image file name is empty");
  MapFile out;
  const map::GridGeometry geometry = read_geometry(root);
  out.rule = read_rule(root);
  const ConfigNode origin = root.at("origin");
  out.nominal = {root.at("resolution").as_double(), origin.at(std::size_t{0}).as_double(),
                 origin.at(std::size_t{1}).as_double(), geometry.origin_yaw};
  const std::filesystem::path name(image_name);
  out.image_path = name.is_absolute() ? name : base_dir / name;
  const map::GrayImage pixels = read_map_image(out.image_path);
  if (out.rule.mode == map::MapMode::kRaw &&
      std::any_of(pixels.alpha.begin(), pixels.alpha.end(), [](auto a) { return a < 255; })) {
    image.fail(out.image_path.string() +
               ": raw mode with translucent pixels is not supported (their gray level is lost "
               "in decoding)");
  }
  out.grid = map::grid_from_image(pixels, out.rule, geometry);
  return out;
}

MapFile load_map(const std::filesystem::path& yaml_path) {
  return map_from(config::load_yaml_file(yaml_path), yaml_path.parent_path());
}

}  // namespace vtt::map_io
