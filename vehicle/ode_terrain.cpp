#include "vehicle/ode_terrain.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include <ode/ode.h>

namespace msh::vehicle {

namespace {

// The smallest float not below v (block maxima are floats; a bound must not round down).
float float_at_least(double v) {
  float f = static_cast<float>(v);
  if (static_cast<double>(f) < v) f = std::nextafter(f, std::numeric_limits<float>::infinity());
  return f;
}

}  // namespace

OdeTerrain::OdeTerrain(const terrain::Heightmap& heightmap, std::span<const terrain::Rock> rocks,
                       double min_rock_height)
    : heightmap_(heightmap) {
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
  max_top_ = max_h_;
  index_rocks(rocks, min_rock_height);
}

void OdeTerrain::index_rocks(std::span<const terrain::Rock> rocks, double min_rock_height) {
  for (const terrain::Rock& rk : rocks) {
    const double a = 0.5 * rk.diameter;
    const double h = rk.height;
    if (!(h > min_rock_height) || !(a > 0.0) || !rk.center.allFinite() ||
        !std::isfinite(rk.base_z) || !std::isfinite(a) || !std::isfinite(h))
      continue;
    RockSphere s;
    s.radius = (a * a + h * h) / (2.0 * h);
    s.top = rk.base_z + h;
    s.center = Eigen::Vector3d(rk.center.x(), rk.center.y(), s.top - s.radius);
    rocks_.push_back(s);
    max_rock_radius_ = std::max(max_rock_radius_, s.radius);
    max_top_ = std::max(max_top_, s.top);
    // The cull's bound: every block the sphere's horizontal disc overlaps holds its top.
    int c0 = 0, c1 = 0, r0 = 0, r1 = 0;
    sample_window(s.center.x(), s.center.y(), s.radius, &c0, &c1, &r0, &r1);
    const float top = float_at_least(s.top);
    for (int br = r0 / kBlock; br <= r1 / kBlock; ++br) {
      for (int bc = c0 / kBlock; bc <= c1 / kBlock; ++bc) {
        float& b = block_max_[static_cast<std::size_t>(br) * static_cast<std::size_t>(block_cols_) +
                              static_cast<std::size_t>(bc)];
        b = std::max(b, top);
      }
    }
  }
  if (rocks_.empty()) return;
  // Bucket by centre (counting sort: rock-list order within a bucket).
  const Eigen::Vector2d ext = heightmap_.max_xy() - heightmap_.min_xy();
  bucket_cols_ = static_cast<int>(ext.x() / kRockBucket) + 1;
  bucket_rows_ = static_cast<int>(ext.y() / kRockBucket) + 1;
  const std::size_t n_buckets =
      static_cast<std::size_t>(bucket_cols_) * static_cast<std::size_t>(bucket_rows_);
  std::vector<std::uint32_t> bucket_of(rocks_.size());
  bucket_start_.assign(n_buckets + 1, 0);
  for (std::size_t i = 0; i < rocks_.size(); ++i) {
    const Eigen::Vector2d rel = (rocks_[i].center.head<2>() - heightmap_.min_xy()) / kRockBucket;
    const int bc = std::clamp(static_cast<int>(std::floor(rel.x())), 0, bucket_cols_ - 1);
    const int br = std::clamp(static_cast<int>(std::floor(rel.y())), 0, bucket_rows_ - 1);
    bucket_of[i] = static_cast<std::uint32_t>(br * bucket_cols_ + bc);
    ++bucket_start_[bucket_of[i] + 1];
  }
  for (std::size_t b = 0; b < n_buckets; ++b)
    bucket_start_[b + 1] += bucket_start_[b];
  bucket_rocks_.resize(rocks_.size());
  std::vector<std::uint32_t> fill(bucket_start_.begin(), bucket_start_.end() - 1);
  for (std::size_t i = 0; i < rocks_.size(); ++i)
    bucket_rocks_[fill[bucket_of[i]]++] = static_cast<std::uint32_t>(i);
}

void OdeTerrain::rocks_near(const Eigen::Vector3d& lo, const Eigen::Vector3d& hi,
                            std::vector<std::uint32_t>* out) const {
  if (rocks_.empty()) return;
  const Eigen::Vector2d o = heightmap_.min_xy();
  const double reach = max_rock_radius_;
  auto bucket = [](double v, int n) {
    // Clamped before the cast: far outside the map is a border bucket (NaN: the first).
    const double b = std::floor(v / kRockBucket);
    return std::isnan(b) ? 0 : static_cast<int>(std::clamp(b, 0.0, static_cast<double>(n - 1)));
  };
  const int b0 = bucket(lo.x() - reach - o.x(), bucket_cols_);
  const int b1 = bucket(hi.x() + reach - o.x(), bucket_cols_);
  const int q0 = bucket(lo.y() - reach - o.y(), bucket_rows_);
  const int q1 = bucket(hi.y() + reach - o.y(), bucket_rows_);
  for (int br = q0; br <= q1; ++br) {
    for (int bc = b0; bc <= b1; ++bc) {
      const auto b = static_cast<std::size_t>(br * bucket_cols_ + bc);
      for (std::uint32_t k = bucket_start_[b]; k < bucket_start_[b + 1]; ++k) {
        const std::uint32_t i = bucket_rocks_[k];
        const RockSphere& s = rocks_[i];
        const Eigen::Vector3d c = s.center;
        const double r = s.radius;
        if (c.x() + r < lo.x() || c.x() - r > hi.x() || c.y() + r < lo.y() || c.y() - r > hi.y() ||
            s.top < lo.z() || c.z() - r > hi.z())
          continue;
        out->push_back(i);
      }
    }
  }
}

double OdeTerrain::surface_at(double x, double y) const {
  double h = height_at(x, y);
  if (rocks_.empty()) return h;
  // Shared read-only by concurrent trials: no scratch member (this is not a per-step query).
  std::vector<std::uint32_t> near;
  rocks_near(Eigen::Vector3d(x, y, -1e300), Eigen::Vector3d(x, y, 1e300), &near);
  for (std::uint32_t i : near) {
    const RockSphere& s = rocks_[i];
    const double d2 = (s.center.head<2>() - Eigen::Vector2d(x, y)).squaredNorm();
    if (d2 < s.radius * s.radius)
      h = std::max(h, s.center.z() + std::sqrt(s.radius * s.radius - d2));
  }
  return h;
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
