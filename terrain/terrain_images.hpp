#pragma once
#include <cstdint>
#include <filesystem>
#include <vector>

#include "terrain/hazard_map.hpp"
#include "terrain/heightmap.hpp"

namespace msh::terrain {

/// An 8-bit image, row 0 at the north edge (as maps are viewed), `channels` interleaved (BGR).
struct Image8 {
  int width = 0;
  int height = 0;
  int channels = 1;
  std::vector<std::uint8_t> pixels;
};

/// Hillshade by Horn's (1981) gradient and the standard illumination model (Burrough &
/// McDonnell 1998, "Principles of GIS", ch. 8): 255 * max(0, cos(zenith) cos(slope) +
/// sin(zenith) sin(slope) cos(azimuth - aspect)); sun azimuth clockwise from north.
Image8 hillshade(const Heightmap& heightmap, double sun_azimuth_deg = 315.0,
                 double sun_altitude_deg = 45.0);
/// Slope [deg] per cell from Horn's gradient, mapped linearly from 0 (black) to max_slope_deg
/// (white, and everything steeper).
Image8 slope_image(const Heightmap& heightmap, double max_slope_deg = 45.0);
/// Hazard map in colour over a hillshade: safe green, slope red, roughness yellow, rock
/// magenta, outside the map grey, no data (unknown ground) near black.
Image8 hazard_image(const HazardMap& hazard);
/// Writes an Image8 as PNG (OpenCV). Throws std::runtime_error naming the file on failure.
void write_png(const Image8& image, const std::filesystem::path& path);

}  // namespace msh::terrain
