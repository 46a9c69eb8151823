#include "terrain/terrain_images.hpp"

#include <gtest/gtest.h>
#include <unistd.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <functional>
#include <numbers>
#include <stdexcept>

namespace msh::terrain {
namespace {

Heightmap make(int n, double res, const std::function<double(double, double)>& f) {
  const Eigen::Vector2d origin(-(n - 1) * res / 2.0, -(n - 1) * res / 2.0);
  std::vector<float> h(static_cast<std::size_t>(n) * static_cast<std::size_t>(n));
  for (int r = 0; r < n; ++r) {
    for (int c = 0; c < n; ++c) {
      h[static_cast<std::size_t>(r) * static_cast<std::size_t>(n) + static_cast<std::size_t>(c)] =
          static_cast<float>(f(origin.x() + c * res, origin.y() + r * res));
    }
  }
  return Heightmap(n, n, res, origin, std::move(h));
}

TEST(TerrainImages, HillshadeOfKnownPlanes) {
  // Flat ground under a 45 deg sun: 255 cos(45 deg) = 180.3.
  const Image8 flat = hillshade(make(20, 1.0, [](double, double) { return 5.0; }));
  EXPECT_EQ(flat.width, 20);
  EXPECT_EQ(flat.pixels[10 * 20 + 10], 180);
  // A 45 deg slope facing the sun (rising to the south-east, so facing north-west = azimuth
  // 315): the sun is along its normal, full brightness.
  const double g = 1.0 / std::sqrt(2.0);
  const Image8 facing = hillshade(make(20, 1.0, [g](double x, double y) { return g * (x - y); }));
  EXPECT_EQ(facing.pixels[10 * 20 + 10], 255);
  // The opposite slope is in shadow.
  const Image8 away = hillshade(make(20, 1.0, [g](double x, double y) { return -g * (x - y); }));
  EXPECT_EQ(away.pixels[10 * 20 + 10], 0);
}

TEST(TerrainImages, SlopeImageScalesDegrees) {
  const double t = std::tan(22.5 * std::numbers::pi / 180.0);
  const Image8 im = slope_image(make(20, 0.5, [t](double x, double) { return t * x; }), 45.0);
  EXPECT_NEAR(im.pixels[10 * 20 + 10], 128, 1);
}

TEST(TerrainImages, HazardImageColoursAndNorthUp) {
  // Steep in the north half, flat in the south half.
  const Heightmap hm = make(40, 0.25, [](double x, double y) { return y > 0.0 ? 0.5 * x : 0.0; });
  const HazardMap map(hm, {}, HazardLimits{});
  const Image8 im = hazard_image(map);
  ASSERT_EQ(im.channels, 3);
  auto px = [&](int x, int y) {
    return &im.pixels[static_cast<std::size_t>((y * im.width + x) * 3)];
  };
  // Image row 0 is north: the steep half is on top, red (BGR: red in channel 2).
  EXPECT_GT(px(20, 6)[2], 100);
  EXPECT_EQ(px(20, 6)[1], 0);
  // South half safe: green.
  EXPECT_GT(px(20, 33)[1], 100);
  EXPECT_EQ(px(20, 33)[2], 0);
  // Border: footprint outside the map, grey.
  EXPECT_EQ(px(0, 20)[0], px(0, 20)[1]);
}

TEST(TerrainImages, WritesPngAndReportsFailures) {
  const auto dir =
      std::filesystem::temp_directory_path() / ("msh_png_" + std::to_string(::getpid()));
  std::filesystem::create_directories(dir);
  const Image8 im = hillshade(make(16, 1.0, [](double x, double y) { return std::sin(x) * y; }));
  write_png(im, dir / "shade.png");
  std::ifstream in(dir / "shade.png", std::ios::binary);
  char sig[8] = {};
  in.read(sig, 8);
  EXPECT_EQ(std::string(sig + 1, 3), "PNG");
  EXPECT_THROW(write_png(im, dir / "no" / "such" / "dir.png"), std::runtime_error);
  EXPECT_THROW(write_png(Image8{}, dir / "empty.png"), std::runtime_error);
  std::filesystem::remove_all(dir);
}

}  // namespace
}  // namespace msh::terrain
