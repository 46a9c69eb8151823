#include "vehicle/ode_terrain.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include <ode/ode.h>

namespace msh::vehicle {

OdeTerrain::OdeTerrain(const terrain::Heightmap& heightmap) : heightmap_(heightmap) {
  const int cols = heightmap.cols();
  const int rows = heightmap.rows();
  samples_.resize(static_cast<std::size_t>(cols) * static_cast<std::size_t>(rows));
  for (int j = 0; j < rows; ++j) {
    for (int i = 0; i < cols; ++i) {
      samples_[static_cast<std::size_t>(j) * static_cast<std::size_t>(cols) +
               static_cast<std::size_t>(i)] = heightmap.cell(i, rows - 1 - j);
    }
  }
  const Eigen::Vector2d range = heightmap.height_range();
  min_h_ = range[0];
  max_h_ = range[1];
  // Block maxima for max_height_near. Heightmap samples are floats: the float maximum is exact.
  block_cols_ = (cols + kBlock - 1) / kBlock;
  const int block_rows = (rows + kBlock - 1) / kBlock;
  block_max_.assign(static_cast<std::size_t>(block_cols_) * static_cast<std::size_t>(block_rows),
                    -std::numeric_limits<float>::infinity());
  for (int r = 0; r < rows; ++r) {
    for (int c = 0; c < cols; ++c) {
      float& b =
          block_max_[static_cast<std::size_t>(r / kBlock) * static_cast<std::size_t>(block_cols_) +
                     static_cast<std::size_t>(c / kBlock)];
      b = std::max(b, static_cast<float>(heightmap.cell(c, r)));
    }
  }
}

double OdeTerrain::height_at(double x, double y) const {
  return heightmap_.height_at(x, y);
}

void OdeTerrain::sample_window(double x, double y, double radius, int* c0, int* c1, int* r0,
                               int* r1) const {
  const double res = heightmap_.resolution();
  const Eigen::Vector2d o = heightmap_.origin();
  *c0 = std::clamp(static_cast<int>(std::floor((x - radius - o.x()) / res)), 0,
                   heightmap_.cols() - 1);
  *c1 =
      std::clamp(static_cast<int>(std::ceil((x + radius - o.x()) / res)), 0, heightmap_.cols() - 1);
  *r0 = std::clamp(static_cast<int>(std::floor((y - radius - o.y()) / res)), 0,
                   heightmap_.rows() - 1);
  *r1 =
      std::clamp(static_cast<int>(std::ceil((y + radius - o.y()) / res)), 0, heightmap_.rows() - 1);
}

double OdeTerrain::max_height_near(double x, double y, double radius) const {
  int c0 = 0, c1 = 0, r0 = 0, r1 = 0;
  sample_window(x, y, radius, &c0, &c1, &r0, &r1);
  float h = -std::numeric_limits<float>::infinity();
  for (int br = r0 / kBlock; br <= r1 / kBlock; ++br) {
    for (int bc = c0 / kBlock; bc <= c1 / kBlock; ++bc)
      h = std::max(h,
                   block_max_[static_cast<std::size_t>(br) * static_cast<std::size_t>(block_cols_) +
                              static_cast<std::size_t>(bc)]);
  }
  return static_cast<double>(h);
}

double OdeTerrain::max_sample_near(double x, double y, double radius) const {
  int c0 = 0, c1 = 0, r0 = 0, r1 = 0;
  sample_window(x, y, radius, &c0, &c1, &r0, &r1);
  double h = -1e300;
  for (int r = r0; r <= r1; ++r) {
    for (int c = c0; c <= c1; ++c)
      h = std::max(h, static_cast<double>(heightmap_.cell(c, r)));
  }
  return h;
}

OdeTerrain::Geom::Geom(const OdeTerrain& t, dxSpace* space) {
  const auto& hm = t.heightmap_;
  const double width = (hm.cols() - 1) * hm.resolution();
  const double depth = (hm.rows() - 1) * hm.resolution();
  data_ = dGeomHeightfieldDataCreate();
  // Thickness below the lowest sample keeps fast bodies from tunnelling under the surface.
  dGeomHeightfieldDataBuildDouble(data_, t.samples_.data(), 0, width, depth, hm.cols(), hm.rows(),
                                  1.0, 0.0, 10.0, 0);
  dGeomHeightfieldDataSetBounds(data_, t.min_h_, t.max_h_);
  geom_ = dCreateHeightfield(space, data_, 1);
  const Eigen::Vector2d c = hm.origin() + 0.5 * Eigen::Vector2d(width, depth);
  dGeomSetPosition(geom_, c.x(), c.y(), 0.0);
  // Columns of R are the images of local x, y, z: x -> x, y -> +z, z -> -y.
  dMatrix3 r = {1, 0, 0, 0, 0, 0, -1, 0, 0, 1, 0, 0};
  dGeomSetRotation(geom_, r);
}

OdeTerrain::Geom::~Geom() {
  dGeomDestroy(geom_);
  dGeomHeightfieldDataDestroy(data_);
}

}  // namespace msh::vehicle
