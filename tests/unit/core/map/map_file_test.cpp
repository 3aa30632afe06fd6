#include "map_io/map_file.hpp"

#include <cairo.h>
#include <gtest/gtest.h>

#include <cstdint>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <iterator>
#include <string>
#include <vector>

#include "../../config/error_matchers.hpp"
#include "../../config/temp_dir.hpp"
#include "core/map/grid_boxes.hpp"
#include "grid_check.hpp"
#include "map_io/map_image.hpp"

namespace vtt::map_io {
namespace {

using config::testing::expect_config_error;
using config::testing::TempDir;
using map::kFree;
using map::kOccupied;
using map::kUnknown;

const std::filesystem::path kMaps = std::filesystem::path(VTT_SOURCE_DIR) / "config" / "maps";

long long count(const map::OccupancyGrid& grid, std::int8_t value) {
  long long n = 0;
  for (const std::int8_t c : grid.cells) n += c == value ? 1 : 0;
  return n;
}

TEST(MapFile, DepotLoadsAsMapServerReadsIt) {
  const MapFile m = load_map(kMaps / "depot.yaml");
  EXPECT_EQ(m.grid.width, 604);
  EXPECT_EQ(m.grid.height, 307);
  EXPECT_TRUE(m.grid.geometry.resolution.contains(0.05));
  EXPECT_FALSE(m.grid.geometry.resolution.is_point());  // 0.05 is no double: its enclosure
  EXPECT_EQ(m.grid.geometry.origin_x, Interval(0.0));
  EXPECT_EQ(m.nominal.resolution, 0.05);  // the nearest double, as map_server reads it
  EXPECT_TRUE(m.grid.geometry.resolution.contains(m.nominal.resolution));
  EXPECT_EQ(m.rule.mode, map::MapMode::kTrinary);
  // The reference README: 5947 occupied pixels, the rest free.
  EXPECT_EQ(count(m.grid, kOccupied), 5947);
  EXPECT_EQ(count(m.grid, kFree), 604LL * 307 - 5947);
  // Row 0 is the image's last row.
  const map::GrayImage image = read_map_image(m.image_path);
  for (int i = 0; i < m.grid.width; ++i) {
    const std::uint8_t bottom = image.gray[static_cast<std::size_t>(306) * 604 + i];
    ASSERT_EQ(m.grid.at(i, 0), map::pixel_occupancy(m.rule, bottom)) << i;
  }
}

TEST(MapFile, Tb3SandboxHasUnknownCells) {
  const MapFile m = load_map(kMaps / "tb3_sandbox.yaml");
  EXPECT_EQ(m.grid.width, 384);
  EXPECT_EQ(m.grid.height, 384);
  EXPECT_TRUE(m.grid.geometry.origin_x.contains(-10.0));
  EXPECT_EQ(m.nominal.origin_x, -10.0);
  EXPECT_EQ(m.nominal.origin_y, -10.0);
  EXPECT_GT(count(m.grid, kUnknown), 0);  // grey 205 against free_thresh 0.196
  EXPECT_GT(count(m.grid, kOccupied), 0);
  EXPECT_GT(count(m.grid, kFree), 0);
}

TEST(MapFile, ShippedMapsBoxesMatchTheGridCellByCell) {
  for (const char* name : {"depot.yaml", "tb3_sandbox.yaml"}) {
    const MapFile m = load_map(kMaps / name);
    const map::MapBoxes boxes = map::map_boxes(m.grid);
    map::testing::expect_boxes_match_grid(m.grid, boxes);
    const std::size_t runs = map::merge_obstacle_cells(m.grid, map::MergeMethod::kRowRuns).size();
    EXPECT_LT(boxes.obstacles.size(), runs) << name;
    std::cout << name << ": " << boxes.obstacles.size() << " boxes (" << runs << " row runs)\n";
  }
}

const char* const kGoodYaml =
    "image: map.pgm\nresolution: 0.1\norigin: [1.0, 2.0, 0.0]\nnegate: 0\n"
    "occupied_thresh: 0.65\nfree_thresh: 0.25\n";

TEST(MapFile, P2AndP5ReadTheSamePixels) {
  TempDir dir;
  dir.write("map.pgm", std::string("P5\n# comment\n3 2\n255\n") + '\0' + '\xff' + '\xcd' + '\x80' +
                           '\0' + '\xff');
  const MapFile p5 = load_map(dir.write("map.yaml", kGoodYaml));
  dir.write("map.pgm", "P2\n3 2\n# comment\n255\n0 255 205\n128 0 255\n");
  const MapFile p2 = load_map(dir.write("map.yaml", kGoodYaml));
  EXPECT_EQ(p5.grid.cells, p2.grid.cells);
  EXPECT_EQ(p5.grid.at(0, 1), kOccupied);
  EXPECT_EQ(p5.grid.at(0, 0), kUnknown);  // 128: n = 0.498
  EXPECT_EQ(p5.image_path, dir.path() / "map.pgm");
}

TEST(MapFile, NegateAndModeKeys) {
  TempDir dir;
  dir.write("map.pgm", "P2\n2 1\n255\n0 60\n");
  const std::string base =
      "image: map.pgm\nresolution: 0.1\norigin: [0, 0, 0]\n"
      "occupied_thresh: 0.65\nfree_thresh: 0.25\n";
  const MapFile negated = load_map(dir.write("a.yaml", base + "negate: 1\nmode: Raw\n"));
  EXPECT_TRUE(negated.rule.negate);
  EXPECT_EQ(negated.rule.mode, map::MapMode::kRaw);
  EXPECT_EQ(negated.grid.at(1, 0), 60);
  const MapFile boolean = load_map(dir.write("b.yaml", base + "negate: true\n"));
  EXPECT_TRUE(boolean.rule.negate);
  EXPECT_EQ(boolean.grid.at(0, 0), kFree);
}

TEST(MapFile, BadYamlNamesFileLineAndKey) {
  TempDir dir;
  dir.write("map.pgm", "P2\n1 1\n255\n0\n");
  const auto yaml = [&](const std::string& text) { return dir.write("bad.yaml", text); };
  const std::string file = (dir.path() / "bad.yaml").string();
  const auto load = [&](const std::filesystem::path& p) { return [p] { (void)load_map(p); }; };
  expect_config_error(
      load(yaml("image: map.pgm\norigin: [0, 0, 0]\nnegate: 0\noccupied_thresh: 0.65\n"
                "free_thresh: 0.25\n")),
      file, 1, 1, "", "resolution");
  expect_config_error(load(yaml(std::string(kGoodYaml) + "mode: binary\n")), file, 7, 7, "mode",
                      "unknown mode");
  expect_config_error(load(yaml("image: map.pgm\nresolution: 0.1\norigin: [0, 0]\nnegate: 0\n"
                                "occupied_thresh: 0.65\nfree_thresh: 0.25\n")),
                      file, 3, 9, "origin", "[x, y, yaw]");
  expect_config_error(load(yaml("image: map.pgm\nresolution: -0.1\norigin: [0, 0, 0]\nnegate: 0\n"
                                "occupied_thresh: 0.65\nfree_thresh: 0.25\n")),
                      file, 2, 13, "resolution", "> 0");
  expect_config_error(load(yaml("image: map.pgm\nresolution: 0.1\norigin: [0, 0, 0]\nnegate: 0\n"
                                "occupied_thresh: 1.5\nfree_thresh: 0.25\n")),
                      file, 5, 18, "occupied_thresh", "");
  expect_config_error(load(yaml(std::string(kGoodYaml) + "ocupied_thresh: 0.6\n")), file, 7, 1,
                      "ocupied_thresh", "");
  expect_config_error(load(yaml("image: ''\nresolution: 0.1\norigin: [0, 0, 0]\nnegate: 0\n"
                                "occupied_thresh: 0.65\nfree_thresh: 0.25\n")),
                      file, 1, 8, "image", "empty");
}

TEST(MapFile, BadImageNamesTheImageAndWhatIsWrong) {
  TempDir dir;
  const std::filesystem::path yaml = dir.write("map.yaml", kGoodYaml);
  const std::string image = (dir.path() / "map.pgm").string();
  const auto load = [&] { (void)load_map(yaml); };
  expect_config_error(load, image, 0, 0, "", "cannot open");
  dir.write("map.pgm", std::string("P5\n4 4\n255\n") + "abc");
  expect_config_error(load, image, 0, 0, "", "truncated pixel data");
  dir.write("map.pgm", "P2\n2 2\n255\n0 0\n0 300\n");
  expect_config_error(load, image, 5, 0, "", "bad pixel value '300'");
  dir.write("map.pgm", "P2\n2 2\n255\n0 0\n0\n");
  expect_config_error(load, image, 6, 0, "", "truncated");
  dir.write("map.pgm", "P5\n2 x\n255\n");
  expect_config_error(load, image, 2, 0, "", "bad height 'x'");
  dir.write("map.pgm", "P5\n1 1\n65535\n\x01\x02");
  expect_config_error(load, image, 3, 0, "", "maxval 65535 is not supported");
  dir.write("map.pgm", "P5\n65536 65536\n255\n");
  expect_config_error(load, image, 2, 0, "", "larger than");
  dir.write("map.pgm", "GIF89a");
  expect_config_error(load, image, 0, 0, "", "unsupported image format");
}

TEST(MapFile, DecodesFromMemoryAsFromTheFile) {
  const std::filesystem::path pgm = kMaps / "depot.pgm";
  const map::GrayImage from_file = read_map_image(pgm);
  std::ifstream in(pgm, std::ios::binary);
  const std::vector<unsigned char> bytes((std::istreambuf_iterator<char>(in)),
                                         std::istreambuf_iterator<char>());
  const map::GrayImage from_memory = decode_map_image(bytes, "depot in memory");
  EXPECT_EQ(from_memory.gray, from_file.gray);
  EXPECT_EQ(from_memory.width, 604);
  expect_config_error(
      [&] {
        (void)decode_map_image({'P', '5'}, "x");
      },
      "x", 1, 0, "", "width missing");
}

// A PNG written by cairo (RGB24 or ARGB32) from gray levels and alphas.
void write_png(const std::filesystem::path& path, int w, int h, const std::uint32_t* argb,
               bool alpha) {
  cairo_surface_t* s =
      cairo_image_surface_create(alpha ? CAIRO_FORMAT_ARGB32 : CAIRO_FORMAT_RGB24, w, h);
  cairo_surface_flush(s);
  unsigned char* data = cairo_image_surface_get_data(s);
  const int stride = cairo_image_surface_get_stride(s);
  for (int y = 0; y < h; ++y) {
    auto* row = reinterpret_cast<std::uint32_t*>(data + static_cast<std::ptrdiff_t>(y) * stride);
    for (int x = 0; x < w; ++x) row[x] = argb[y * w + x];
  }
  cairo_surface_mark_dirty(s);
  ASSERT_EQ(cairo_surface_write_to_png(s, path.c_str()), CAIRO_STATUS_SUCCESS);
  cairo_surface_destroy(s);
}

TEST(MapFile, PngGrayAndAlpha) {
  TempDir dir;
  const std::string yaml =
      "image: map.png\nresolution: 0.1\norigin: [0, 0, 0]\nnegate: 0\n"
      "occupied_thresh: 0.65\nfree_thresh: 0.25\n";
  const std::uint32_t gray[] = {0xFF000000, 0xFFFFFFFF, 0xFFCDCDCD, 0xFF808080};
  write_png(dir.path() / "map.png", 2, 2, gray, false);
  const MapFile m = load_map(dir.write("map.yaml", yaml));
  dir.write("map.pgm", "P2\n2 2\n255\n0 255\n205 128\n");
  const MapFile same = load_map(dir.write("pgm.yaml", kGoodYaml));
  EXPECT_EQ(m.grid.cells, same.grid.cells);
  const std::uint32_t translucent[] = {0xFF000000, 0x00000000, 0x80808080, 0xFFFFFFFF};
  write_png(dir.path() / "map.png", 2, 2, translucent, true);
  const MapFile a = load_map(dir.write("map.yaml", yaml));
  EXPECT_EQ(a.grid.at(0, 1), kOccupied);
  EXPECT_EQ(a.grid.at(1, 1), kUnknown);
  EXPECT_EQ(a.grid.at(0, 0), kUnknown);
  EXPECT_EQ(a.grid.at(1, 0), kFree);
  const std::filesystem::path raw = dir.write("raw.yaml", yaml + "mode: raw\n");
  expect_config_error([&] { (void)load_map(raw); }, raw.string(), 1, 8, "image", "translucent");
  const std::uint32_t colour[] = {0xFF000000, 0xFFFF0000, 0xFF000000, 0xFF000000};
  write_png(dir.path() / "map.png", 2, 2, colour, false);
  expect_config_error([&] { (void)load_map(dir.path() / "map.yaml"); },
                      (dir.path() / "map.png").string(), 0, 0, "", "not gray");
}

}  // namespace
}  // namespace vtt::map_io
