#include "terrain/terrain_images.hpp"

#include <opencv2/core.hpp>
#include <opencv2/imgcodecs.hpp>

#include <algorithm>
#include <cmath>
#include <numbers>
#include <stdexcept>

namespace msh::terrain {
namespace {

constexpr double kDegToRad = std::numbers::pi / 180.0;

// Horn (1981, Proc. IEEE 69(1), 14-47) 3x3 gradient (dz/dx east, dz/dy north), clamped borders.
Eigen::Vector2d horn_gradient(const Heightmap& hm, int c, int r) {
  auto z = [&](int dc, int dr) {
    return static_cast<double>(
        hm.cell(std::clamp(c + dc, 0, hm.cols() - 1), std::clamp(r + dr, 0, hm.rows() - 1)));
  };
  const double s = 8.0 * hm.resolution();
  const double gx =
      ((z(1, 1) + 2.0 * z(1, 0) + z(1, -1)) - (z(-1, 1) + 2.0 * z(-1, 0) + z(-1, -1))) / s;
  const double gy =
      ((z(-1, 1) + 2.0 * z(0, 1) + z(1, 1)) - (z(-1, -1) + 2.0 * z(0, -1) + z(1, -1))) / s;
  return {gx, gy};
}

std::size_t pix(const Image8& im, int x, int y) {
  return (static_cast<std::size_t>(y) * static_cast<std::size_t>(im.width) +
          static_cast<std::size_t>(x)) *
         static_cast<std::size_t>(im.channels);
}

Image8 blank(const Heightmap& hm, int channels) {
  Image8 im;
  im.width = hm.cols();
  im.height = hm.rows();
  im.channels = channels;
  im.pixels.assign(static_cast<std::size_t>(im.width) * static_cast<std::size_t>(im.height) *
                       static_cast<std::size_t>(channels),
                   0);
  return im;
}

}  // namespace

Image8 hillshade(const Heightmap& hm, double sun_azimuth_deg, double sun_altitude_deg) {
  Image8 im = blank(hm, 1);
  const double zenith = (90.0 - sun_altitude_deg) * kDegToRad;
  const double az = sun_azimuth_deg * kDegToRad;
  // Unit vector towards the sun in ENU.
  const Eigen::Vector3d sun(std::sin(zenith) * std::sin(az), std::sin(zenith) * std::cos(az),
                            std::cos(zenith));
  for (int r = 0; r < hm.rows(); ++r) {
    for (int c = 0; c < hm.cols(); ++c) {
      const Eigen::Vector2d g = horn_gradient(hm, c, r);
      const Eigen::Vector3d n = Eigen::Vector3d(-g.x(), -g.y(), 1.0).normalized();
      const double v = std::max(0.0, n.dot(sun));
      im.pixels[pix(im, c, hm.rows() - 1 - r)] = static_cast<std::uint8_t>(std::lround(255.0 * v));
    }
  }
  return im;
}

Image8 slope_image(const Heightmap& hm, double max_slope_deg) {
  Image8 im = blank(hm, 1);
  for (int r = 0; r < hm.rows(); ++r) {
    for (int c = 0; c < hm.cols(); ++c) {
      const double slope = std::atan(horn_gradient(hm, c, r).norm()) / kDegToRad;
      const double v = std::clamp(slope / max_slope_deg, 0.0, 1.0);
      im.pixels[pix(im, c, hm.rows() - 1 - r)] = static_cast<std::uint8_t>(std::lround(255.0 * v));
    }
  }
  return im;
}

Image8 hazard_image(const HazardMap& hazard) {
  const Heightmap& hm = hazard.heightmap();
  const Image8 shade = hillshade(hm);
  Image8 im = blank(hm, 3);
  for (int r = 0; r < hm.rows(); ++r) {
    for (int c = 0; c < hm.cols(); ++c) {
      const HazardAssessment a = hazard.cell(c, r);
      // BGR colours.
      std::uint8_t col[3] = {0, 200, 0};
      if (a.flags & kHazardOutside) {
        col[0] = col[1] = col[2] = 128;
      } else if (a.flags & kHazardUnknown) {
        col[0] = col[1] = col[2] = 40;  // no data: near black, whatever the fill looks like
      } else if (a.flags & kHazardRock) {
        col[0] = 255;
        col[1] = 0;
        col[2] = 255;
      } else if (a.flags & kHazardSlope) {
        col[0] = 0;
        col[1] = 0;
        col[2] = 255;
      } else if (a.flags & kHazardRoughness) {
        col[0] = 0;
        col[1] = 255;
        col[2] = 255;
      }
      const int y = hm.rows() - 1 - r;
      const double s = shade.pixels[pix(shade, c, y)] / 255.0;
      for (int k = 0; k < 3; ++k) {
        im.pixels[pix(im, c, y) + static_cast<std::size_t>(k)] =
            static_cast<std::uint8_t>(std::lround(col[k] * (0.45 + 0.55 * s)));
      }
    }
  }
  return im;
}

void write_png(const Image8& image, const std::filesystem::path& path) {
  if (image.width <= 0 || image.height <= 0 || (image.channels != 1 && image.channels != 3)) {
    throw std::runtime_error(path.string() + ": empty or unsupported image");
  }
  const cv::Mat m(image.height, image.width, image.channels == 1 ? CV_8UC1 : CV_8UC3,
                  const_cast<std::uint8_t*>(image.pixels.data()));
  bool ok = false;
  try {
    ok = cv::imwrite(path.string(), m);
  } catch (const cv::Exception& e) {
    throw std::runtime_error(path.string() + ": cannot write PNG (" + e.what() + ")");
  }
  if (!ok) throw std::runtime_error(path.string() + ": cannot write PNG");
}

}  // namespace msh::terrain
