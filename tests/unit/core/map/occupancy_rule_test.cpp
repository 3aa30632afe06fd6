#include "core/map/occupancy_rule.hpp"

#include <gtest/gtest.h>

#include <Eigen/Core>
#include <cmath>
#include <cstdint>
#include <vector>

namespace vtt::map {
namespace {

// map_server's n for a pixel: 1 - gray / 255 in float (negate 0), gray / 255 (negate 1).
float occupancy_ratio(int gray, bool negate) {
  const float n = static_cast<float>(gray) / 255.0F;
  return negate ? n : 1.0F - n;
}

// An independent oracle: the 256 gray levels through Eigen array expressions of the shape
// map_server evaluates (float arrays against double thresholds, which Eigen 3.4 converts to
// float), masks applied in its order (occupied, then free, then scale's in-between values).
// (-Wfloat-conversion would flag that very conversion, which is what is being reproduced.)
#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Wfloat-conversion"
std::vector<int> eigen_oracle(const OccupancyRule& rule) {
  Eigen::ArrayXf n(256);
  for (int g = 0; g < 256; ++g) n(g) = static_cast<float>(g);
  n = n / 255.0F;
  if (!rule.negate) n = 1.0F - n;
  Eigen::ArrayXi result = Eigen::ArrayXi::Constant(256, -1);
  result = (n >= rule.occupied_thresh).select(Eigen::ArrayXi::Constant(256, 100), result);
  result = (n <= rule.free_thresh).select(Eigen::ArrayXi::Constant(256, 0), result);
  if (rule.mode == MapMode::kScale) {
    const Eigen::ArrayXf scaled =
        ((n - rule.free_thresh) / (rule.occupied_thresh - rule.free_thresh)) * 100.0F;
    const Eigen::ArrayXi rounded = scaled.round().cast<int>();
    result = ((n > rule.free_thresh) && (n < rule.occupied_thresh)).select(rounded, result);
  }
  return {result.begin(), result.end()};
}
#pragma GCC diagnostic pop

TEST(OccupancyRule, AgreesWithAnEigenOracleOfMapServersExpressions) {
  const float n89 = 1.0F - 89.0F / 255.0F;
  const double thresholds[] = {0.0,
                               0.1,
                               0.196,
                               0.25,
                               0.5,
                               0.65,
                               0.9,
                               1.0,
                               static_cast<double>(n89),
                               std::nextafter(static_cast<double>(n89), 1.0)};
  int compared = 0;
  for (const MapMode mode : {MapMode::kTrinary, MapMode::kScale}) {
    for (const bool negate : {false, true}) {
      for (const double occupied : thresholds) {
        for (const double free : thresholds) {
          const OccupancyRule rule{mode, negate, occupied, free};
          const std::vector<int> expected = eigen_oracle(rule);
          for (int g = 0; g < 256; ++g) {
            ASSERT_EQ(pixel_occupancy(rule, static_cast<std::uint8_t>(g)), expected[g])
                << "gray " << g << " mode " << map_mode_name(mode) << " negate " << negate
                << " occupied " << occupied << " free " << free;
            ++compared;
          }
        }
      }
    }
  }
  EXPECT_EQ(compared, 2 * 2 * 10 * 10 * 256);
}

TEST(OccupancyRule, TrinaryBlackIsOccupiedWhiteFreeGreyUnknown) {
  const OccupancyRule rule{MapMode::kTrinary, false, 0.65, 0.196};
  EXPECT_EQ(pixel_occupancy(rule, 0), kOccupied);
  EXPECT_EQ(pixel_occupancy(rule, 254), kFree);
  EXPECT_EQ(pixel_occupancy(rule, 255), kFree);
  // 205 (the grey of map_saver's unknown): n = 50/255 = 0.19607..., above 0.196: unknown;
  // with depot's free_thresh 0.25 it is free.
  EXPECT_EQ(pixel_occupancy(rule, 205), kUnknown);
  EXPECT_EQ(pixel_occupancy(OccupancyRule{MapMode::kTrinary, false, 0.65, 0.25}, 205), kFree);
}

TEST(OccupancyRule, TrinaryThresholdsAreInclusiveAtTheBoundary) {
  for (int gray = 0; gray < 256; ++gray) {
    const double n = occupancy_ratio(gray, false);  // exactly the float map_server computes
    // occupied_thresh == n: occupied (>=); the next double above: not occupied.
    const OccupancyRule at{MapMode::kTrinary, false, n, -1.0};
    EXPECT_EQ(pixel_occupancy(at, static_cast<std::uint8_t>(gray)), kOccupied) << gray;
    const OccupancyRule above{MapMode::kTrinary, false,
                              static_cast<double>(std::nextafter(static_cast<float>(n), 2.0F)),
                              -1.0};
    EXPECT_EQ(pixel_occupancy(above, static_cast<std::uint8_t>(gray)), kUnknown) << gray;
    // free_thresh == n: free (<=); the next float below: not free.
    const OccupancyRule free_at{MapMode::kTrinary, false, 2.0, n};
    EXPECT_EQ(pixel_occupancy(free_at, static_cast<std::uint8_t>(gray)), kFree) << gray;
    const OccupancyRule below{MapMode::kTrinary, false, 2.0,
                              static_cast<double>(std::nextafter(static_cast<float>(n), -1.0F))};
    EXPECT_EQ(pixel_occupancy(below, static_cast<std::uint8_t>(gray)), kUnknown) << gray;
  }
}

TEST(OccupancyRule, ThresholdsAreComparedAsFloats) {
  // n(gray 89) = 1 - 89/255 in float. A double threshold a hair above n whose float rounds to
  // n counts as reached, as in map_server (its Eigen code converts the threshold to float).
  const float n = occupancy_ratio(89, false);
  const double hair_above = std::nextafter(static_cast<double>(n), 1.0);
  ASSERT_EQ(static_cast<float>(hair_above), n);
  EXPECT_EQ(pixel_occupancy(OccupancyRule{MapMode::kTrinary, false, hair_above, 0.0}, 89),
            kOccupied);
}

TEST(OccupancyRule, FreeWinsWhenBothThresholdsHold) {
  const OccupancyRule overlap{MapMode::kTrinary, false, 0.3, 0.7};
  EXPECT_EQ(pixel_occupancy(overlap, 128), kFree);  // n = 0.498: >= 0.3 and <= 0.7
  EXPECT_EQ(pixel_occupancy(overlap, 0), kOccupied);
}

TEST(OccupancyRule, NegateSwapsBlackAndWhite) {
  const OccupancyRule rule{MapMode::kTrinary, true, 0.65, 0.25};
  EXPECT_EQ(pixel_occupancy(rule, 255), kOccupied);
  EXPECT_EQ(pixel_occupancy(rule, 0), kFree);
  EXPECT_EQ(pixel_occupancy(rule, 128), kUnknown);
  for (int gray = 0; gray < 256; ++gray) {
    EXPECT_EQ(pixel_occupancy(rule, static_cast<std::uint8_t>(gray)),
              pixel_occupancy(OccupancyRule{MapMode::kTrinary, false, 0.65, 0.25},
                              static_cast<std::uint8_t>(255 - gray)))
        << gray;  // 1 - g/255 and (255 - g)/255 agree in float for these thresholds
  }
}

TEST(OccupancyRule, ScaleModeInterpolatesBetweenTheThresholds) {
  const OccupancyRule rule{MapMode::kScale, false, 0.65, 0.25};
  EXPECT_EQ(pixel_occupancy(rule, 0), kOccupied);
  EXPECT_EQ(pixel_occupancy(rule, 255), kFree);
  // gray 140: n = 115/255 = 0.45098; (0.45098 - 0.25) / 0.4 * 100 = 50.245 -> 50.
  EXPECT_EQ(pixel_occupancy(rule, 140), 50);
  int previous = 101;
  for (int gray = 0; gray < 256; ++gray) {
    const int v =
        static_cast<unsigned char>(pixel_occupancy(rule, static_cast<std::uint8_t>(gray)));
    EXPECT_GE(v, 0) << gray;
    EXPECT_LE(v, 100) << gray;
    EXPECT_LE(v, previous) << gray;  // darker is more occupied
    previous = v;
  }
}

TEST(OccupancyRule, RawModeKeepsZeroToHundredElseUnknown) {
  for (const bool negate : {false, true}) {
    const OccupancyRule rule{MapMode::kRaw, negate, 0.65, 0.25};
    for (int gray = 0; gray < 256; ++gray) {
      const int expected = gray <= 100 ? gray : -1;
      EXPECT_EQ(pixel_occupancy(rule, static_cast<std::uint8_t>(gray)), expected) << gray;
      EXPECT_EQ(pixel_occupancy(rule, static_cast<std::uint8_t>(gray), 0), expected) << gray;
    }
  }
}

TEST(OccupancyRule, TranslucentPixelsAreUnknown) {
  for (const MapMode mode : {MapMode::kTrinary, MapMode::kScale}) {
    const OccupancyRule rule{mode, false, 0.65, 0.25};
    EXPECT_EQ(pixel_occupancy(rule, 0, 254), kUnknown);
    EXPECT_EQ(pixel_occupancy(rule, 255, 0), kUnknown);
    EXPECT_EQ(pixel_occupancy(rule, 0, 255), kOccupied);
  }
}

TEST(OccupancyRule, ModeNamesAsMapServerReadsThem) {
  MapMode mode = MapMode::kRaw;
  EXPECT_TRUE(parse_map_mode("Trinary", mode));
  EXPECT_EQ(mode, MapMode::kTrinary);
  EXPECT_TRUE(parse_map_mode("SCALE", mode));
  EXPECT_EQ(mode, MapMode::kScale);
  EXPECT_TRUE(parse_map_mode("raw", mode));
  EXPECT_EQ(mode, MapMode::kRaw);
  EXPECT_FALSE(parse_map_mode("binary", mode));
  EXPECT_EQ(map_mode_name(MapMode::kScale), "scale");
}

TEST(GridFromImage, FlipsRowsSoThatRowZeroIsTheImageBottom) {
  GrayImage image;
  image.width = 3;
  image.height = 2;
  image.gray = {0,   255, 0,  // top row
                255, 255, 0};
  image.alpha = {255, 255, 255, 255, 0, 255};
  GridGeometry geometry;
  geometry.resolution = Interval(0.5);
  const OccupancyGrid grid =
      grid_from_image(image, OccupancyRule{MapMode::kTrinary, false, 0.65, 0.25}, geometry);
  ASSERT_EQ(grid.width, 3);
  ASSERT_EQ(grid.height, 2);
  EXPECT_EQ(grid.at(0, 1), kOccupied);  // image top-left
  EXPECT_EQ(grid.at(1, 1), kFree);
  EXPECT_EQ(grid.at(0, 0), kFree);     // image bottom-left
  EXPECT_EQ(grid.at(1, 0), kUnknown);  // translucent
  EXPECT_EQ(grid.at(2, 0), kOccupied);
  EXPECT_EQ(grid.geometry.resolution, Interval(0.5));
  image.gray.pop_back();
  EXPECT_THROW((void)grid_from_image(image, OccupancyRule{}, geometry), std::invalid_argument);
}

}  // namespace
}  // namespace vtt::map
