// The heightmap ray caster against the plain two-level DDA it replaced (kept below verbatim,
// as of d74bfef, with its grid DDA) and against a dense march along the ray: the faster
// traversal must find exactly the same hits, bit for bit, on many random rays.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <limits>
#include <vector>

#include <Eigen/Geometry>

#include "engine/rng.hpp"
#include "terrain/heightmap_ray_caster.hpp"
#include "terrain/terrain_generator.hpp"

namespace msh::terrain {
namespace {

// ---- Reference: the previous HeightmapRayCaster::cast, unchanged. ----
constexpr double kInf = std::numeric_limits<double>::infinity();

// Visits the cells of a regular 2D grid (origin g, cell size s, n columns x m rows) crossed by
// x(t) = o + t d for t in [t0, t1], in order; visit(i, j, ta, tb) returns true to stop.
template <typename Visit>
bool dda(const Eigen::Vector2d& o, const Eigen::Vector2d& d, const Eigen::Vector2d& g, double s,
         int n, int m, double t0, double t1, Visit&& visit) {
  const double tm = 0.5 * (t0 + std::min(t1, t0 + 1e-9 * s + 1e-12));
  const Eigen::Vector2d p = o + tm * d;
  int i = std::clamp(static_cast<int>(std::floor((p.x() - g.x()) / s)), 0, n - 1);
  int j = std::clamp(static_cast<int>(std::floor((p.y() - g.y()) / s)), 0, m - 1);
  const int si = d.x() > 0.0 ? 1 : -1;
  const int sj = d.y() > 0.0 ? 1 : -1;
  const double dtx = d.x() != 0.0 ? s / std::abs(d.x()) : std::numeric_limits<double>::infinity();
  const double dty = d.y() != 0.0 ? s / std::abs(d.y()) : std::numeric_limits<double>::infinity();
  double tx = std::numeric_limits<double>::infinity();
  if (d.x() != 0.0) tx = (g.x() + (i + (si > 0 ? 1 : 0)) * s - o.x()) / d.x();
  double ty = std::numeric_limits<double>::infinity();
  if (d.y() != 0.0) ty = (g.y() + (j + (sj > 0 ? 1 : 0)) * s - o.y()) / d.y();
  double ta = t0;
  while (ta <= t1) {
    const double tb = std::min({tx, ty, t1});
    if (visit(i, j, ta, tb)) return true;
    if (tb >= t1) break;
    ta = tb;
    if (tx <= ty) {
      i += si;
      tx += dtx;
      if (i < 0 || i >= n) break;
    } else {
      j += sj;
      ty += dty;
      if (j < 0 || j >= m) break;
    }
  }
  return false;
}

// Clips the parameter interval [t0, t1] of x(t) = o + t d to lo <= x <= hi.
bool clip(double o, double d, double lo, double hi, double& t0, double& t1) {
  if (d == 0.0) return o >= lo && o <= hi;
  double a = (lo - o) / d;
  double b = (hi - o) / d;
  if (a > b) std::swap(a, b);
  t0 = std::max(t0, a);
  t1 = std::min(t1, b);
  return t0 <= t1;
}

class ReferenceCaster {
 public:
  explicit ReferenceCaster(const Heightmap& heightmap) : heightmap_(heightmap) {
    const int cols = heightmap_.cols();
    const int rows = heightmap_.rows();
    const Eigen::Vector2d range = heightmap_.height_range();
    z_min_ = range.x();
    z_max_ = range.y();
    cell_max_.resize(static_cast<std::size_t>(cols - 1) * static_cast<std::size_t>(rows - 1));
    for (int r = 0; r + 1 < rows; ++r) {
      for (int c = 0; c + 1 < cols; ++c) {
        cell_max_[static_cast<std::size_t>(r) * static_cast<std::size_t>(cols - 1) +
                  static_cast<std::size_t>(c)] =
            std::max({heightmap_.cell(c, r), heightmap_.cell(c + 1, r), heightmap_.cell(c, r + 1),
                      heightmap_.cell(c + 1, r + 1)});
      }
    }
    block_cols_ = (cols - 1 + kBlock - 1) / kBlock;
    block_rows_ = (rows - 1 + kBlock - 1) / kBlock;
    block_max_.assign(static_cast<std::size_t>(block_cols_) * static_cast<std::size_t>(block_rows_),
                      -std::numeric_limits<float>::infinity());
    for (int r = 0; r + 1 < rows; ++r) {
      for (int c = 0; c + 1 < cols; ++c) {
        float& b = block_max_[static_cast<std::size_t>(r / kBlock) *
                                  static_cast<std::size_t>(block_cols_) +
                              static_cast<std::size_t>(c / kBlock)];
        b = std::max(b, cell_max_[static_cast<std::size_t>(r) * static_cast<std::size_t>(cols - 1) +
                                  static_cast<std::size_t>(c)]);
      }
    }
  }
  [[nodiscard]] RayHit cast(const Eigen::Vector3d& origin, const Eigen::Vector3d& direction,
                            double max_range) const;

 private:
  static constexpr int kBlock = 8;
  Heightmap heightmap_;
  double z_min_ = 0.0;
  double z_max_ = 0.0;
  int block_cols_ = 0;
  int block_rows_ = 0;
  std::vector<float> block_max_;
  std::vector<float> cell_max_;
};

RayHit ReferenceCaster::cast(const Eigen::Vector3d& origin, const Eigen::Vector3d& direction,
                             double max_range) const {
  RayHit none;
  const double len = direction.norm();
  if (!(len > 0.0) || !std::isfinite(len) || !origin.allFinite() || !(max_range >= 0.0))
    return none;
  const Eigen::Vector3d d = direction / len;
  const Heightmap& hm = heightmap_;
  const double res = hm.resolution();
  const Eigen::Vector2d lo = hm.min_xy();
  const Eigen::Vector2d hi = hm.max_xy();

  double t0 = 0.0;
  double t1 = max_range;
  if (!clip(origin.x(), d.x(), lo.x(), hi.x(), t0, t1) ||
      !clip(origin.y(), d.y(), lo.y(), hi.y(), t0, t1)) {
    return none;
  }
  // Below the surface at the first point inside the grid: hit there.
  if (t0 == 0.0 && origin.z() <= hm.height_at(origin.x(), origin.y())) {
    return RayHit{origin, 0.0, true};
  }
  // Only the slab z_min <= z <= z_max can hold a hit.
  double zt0 = t0;
  double zt1 = t1;
  const double eps = 1e-6 * (1.0 + std::max(std::abs(z_min_), std::abs(z_max_)));
  if (!clip(origin.z(), d.z(), z_min_ - eps, z_max_ + eps, zt0, zt1)) return none;
  t0 = zt0;
  t1 = zt1;

  const Eigen::Vector2d o2(origin.x(), origin.y());
  const Eigen::Vector2d d2(d.x(), d.y());
  const int pc = hm.cols() - 1;
  const int pr = hm.rows() - 1;
  const double oz = origin.z();
  const double dz = d.z();
  double t_hit = -1.0;

  // Ray z minus surface height at t, inside patch (i, j).
  auto solve_patch = [&](int i, int j, double ta, double tb) -> bool {
    const double h00 = hm.cell(i, j);
    const double h10 = hm.cell(i + 1, j);
    const double h01 = hm.cell(i, j + 1);
    const double h11 = hm.cell(i + 1, j + 1);
    const double u0 = (origin.x() - (lo.x() + i * res)) / res;
    const double v0 = (origin.y() - (lo.y() + j * res)) / res;
    const double du = d.x() / res;
    const double dv = d.y() / res;
    const double e = h00 - h10 - h01 + h11;
    const double bu = h10 - h00;
    const double bv = h01 - h00;
    // g(t) = oz + dz t - [h00 + bu u + bv v + e u v], u = u0 + du t, v = v0 + dv t.
    const double qa = -e * du * dv;
    const double qb = dz - bu * du - bv * dv - e * (u0 * dv + v0 * du);
    const double qc = oz - h00 - bu * u0 - bv * v0 - e * u0 * v0;
    auto g = [&](double t) { return qc + t * (qb + t * qa); };
    if (g(ta) <= 0.0) {
      t_hit = ta;
      return true;
    }
    double root = kInf;
    const double scale = std::abs(qb) + std::abs(qa) * (tb - ta) + 1e-300;
    if (std::abs(qa) * (tb - ta) < 1e-12 * scale) {
      if (qb != 0.0) root = -qc / qb;
    } else {
      const double disc = qb * qb - 4.0 * qa * qc;
      if (disc >= 0.0) {
        const double sq = std::sqrt(disc);
        const double q = -0.5 * (qb + (qb >= 0.0 ? sq : -sq));
        double r1 = q / qa;
        double r2 = q != 0.0 ? qc / q : kInf;
        if (r1 > r2) std::swap(r1, r2);
        const double sl = 1e-12 * (1.0 + tb);
        if (r1 >= ta - sl && r1 <= tb + sl) {
          root = r1;
        } else if (r2 >= ta - sl && r2 <= tb + sl) {
          root = r2;
        }
      }
    }
    const double slack = 1e-12 * (1.0 + tb);
    if (root >= ta - slack && root <= tb + slack) {
      root = std::clamp(root, ta, tb);
      t_hit = root;
      return true;
    }
    if (g(tb) <= 0.0) {  // rounding put the root just outside: bisect
      double a = ta;
      double b = tb;
      for (int k = 0; k < 60; ++k) {
        const double mid = 0.5 * (a + b);
        (g(mid) > 0.0 ? a : b) = mid;
      }
      t_hit = b;
      return true;
    }
    return false;
  };

  auto visit_block = [&](int bi, int bj, double ta, double tb) -> bool {
    const double zlow = std::min(oz + dz * ta, oz + dz * tb);
    if (zlow >
        eps + block_max_[static_cast<std::size_t>(bj) * static_cast<std::size_t>(block_cols_) +
                         static_cast<std::size_t>(bi)]) {
      return false;
    }
    const Eigen::Vector2d g = lo + Eigen::Vector2d(bi, bj) * (kBlock * res);
    const int n = std::min(kBlock, pc - bi * kBlock);
    const int m = std::min(kBlock, pr - bj * kBlock);
    return dda(o2, d2, g, res, n, m, ta, tb, [&](int i, int j, double ca, double cb) {
      const int ci = bi * kBlock + i;
      const int cj = bj * kBlock + j;
      const double zl = std::min(oz + dz * ca, oz + dz * cb);
      if (zl > eps + cell_max_[static_cast<std::size_t>(cj) * static_cast<std::size_t>(pc) +
                               static_cast<std::size_t>(ci)]) {
        return false;
      }
      return solve_patch(ci, cj, ca, cb);
    });
  };

  if (!dda(o2, d2, lo, kBlock * res, block_cols_, block_rows_, t0, t1, visit_block)) return none;
  RayHit hit;
  hit.hit = true;
  hit.distance = t_hit;
  hit.point = origin + t_hit * d;
  return hit;
}

// ---- Tests. ----

bool same_bits(double a, double b) {
  return std::memcmp(&a, &b, sizeof a) == 0;
}

// Bit-identical hits (flag, distance, point).
::testing::AssertionResult identical(const RayHit& a, const RayHit& b) {
  if (a.hit != b.hit) return ::testing::AssertionFailure() << "hit " << a.hit << " vs " << b.hit;
  if (!same_bits(a.distance, b.distance) || !same_bits(a.point.x(), b.point.x()) ||
      !same_bits(a.point.y(), b.point.y()) || !same_bits(a.point.z(), b.point.z())) {
    return ::testing::AssertionFailure() << "distance " << a.distance << " vs " << b.distance
                                         << " (diff " << (a.distance - b.distance) << ")";
  }
  return ::testing::AssertionSuccess();
}

Heightmap bumpy(int n, double res) {
  std::vector<float> v(static_cast<std::size_t>(n) * static_cast<std::size_t>(n));
  for (int r = 0; r < n; ++r) {
    for (int c = 0; c < n; ++c) {
      v[static_cast<std::size_t>(r) * static_cast<std::size_t>(n) + static_cast<std::size_t>(c)] =
          static_cast<float>(0.5 * std::sin(0.05 * c) * std::cos(0.04 * r) +
                             0.05 * std::sin(0.7 * c));
    }
  }
  return {n, n, res, Eigen::Vector2d(-0.5 * n * res, -0.5 * n * res), std::move(v)};
}

Heightmap mars(int seed) {
  GeneratorParams p;
  p.size_x = 60.0;
  p.size_y = 50.0;  // not square: rows != cols, and neither a multiple of the block size
  p.resolution = 0.25;
  p.crater_density = 3000;
  p.rock_abundance = 0.1;
  return TerrainGenerator(p).generate(static_cast<std::uint64_t>(seed)).heightmap;
}

// A random ray: mostly flight geometry (above the terrain, looking down at 10-80 deg), and
// every awkward case in some proportion — from outside the grid, from below the surface,
// level, upward, axis-aligned, straight down, through grid vertices, short ranges.
struct Ray {
  Eigen::Vector3d o;
  Eigen::Vector3d d;
  double range;
};
Ray random_ray(engine::Rng& rng, const Heightmap& hm) {
  const Eigen::Vector2d lo = hm.min_xy();
  const Eigen::Vector2d hi = hm.max_xy();
  const double res = hm.resolution();
  const double kind = rng.uniform(0.0, 1.0);
  Ray r;
  const double margin = kind < 0.1 ? 20.0 : 0.0;                    // some from outside the grid
  const double ox = rng.uniform(lo.x() - margin, hi.x() + margin);  // one draw per statement
  const double oy = rng.uniform(lo.y() - margin, hi.y() + margin);
  r.o = Eigen::Vector3d(ox, oy, 0.0);
  if (kind > 0.95) {  // on grid lines / vertices
    r.o.x() = lo.x() + std::round((r.o.x() - lo.x()) / res) * res;
    if (kind > 0.975) r.o.y() = lo.y() + std::round((r.o.y() - lo.y()) / res) * res;
  }
  const double ground = hm.height_at(r.o.x(), r.o.y());
  if (kind > 0.1 && kind < 0.13) {
    r.o.z() = ground + rng.uniform(-2.0, 0.05);
  } else {
    r.o.z() = ground + rng.uniform(0.1, 40.0);
  }
  const double az = rng.uniform(0.0, 6.283185307179586);
  double el = -rng.uniform(0.17, 1.4);                          // 10-80 deg down
  if (kind > 0.13 && kind < 0.16) el = rng.uniform(-0.1, 0.3);  // level or upward
  r.d = Eigen::Vector3d(std::cos(az) * std::cos(el), std::sin(az) * std::cos(el), std::sin(el));
  if (kind > 0.16 && kind < 0.18) r.d = Eigen::Vector3d(0, 0, -1);     // straight down
  if (kind > 0.18 && kind < 0.20) r.d = Eigen::Vector3d(1, 0, -0.7);   // in an x-z plane
  if (kind > 0.20 && kind < 0.22) r.d = Eigen::Vector3d(0, -1, -0.3);  // in a y-z plane
  if (kind > 0.22 && kind < 0.24) r.d = Eigen::Vector3d(1, 1, -1.0);   // along diagonals
  r.d *= rng.uniform(0.3, 3.0);                                        // not unit
  r.range = kind > 0.24 && kind < 0.3 ? rng.uniform(0.0, 10.0) : 100.0;
  return r;
}

void expect_identical_on_random_rays(const Heightmap& hm, std::uint64_t seed, int n) {
  const HeightmapRayCaster fast(hm);
  const ReferenceCaster ref(hm);
  engine::Rng rng(seed);
  int hits = 0;
  for (int k = 0; k < n; ++k) {
    const Ray r = random_ray(rng, hm);
    const RayHit a = fast.cast(r.o, r.d, r.range);
    const RayHit b = ref.cast(r.o, r.d, r.range);
    ASSERT_TRUE(identical(a, b)) << "ray " << k << " o " << r.o.transpose() << " d "
                                 << r.d.transpose() << " range " << r.range;
    hits += a.hit ? 1 : 0;
  }
  // The rays are not all trivial misses.
  EXPECT_GT(hits, n / 3);
  EXPECT_LT(hits, n);
}

TEST(HeightmapRayCasterReference, IdenticalHitsOnGeneratedMarsTerrain) {
  expect_identical_on_random_rays(mars(2026), 11, 50000);
  expect_identical_on_random_rays(mars(7), 12, 50000);
}

TEST(HeightmapRayCasterReference, IdenticalHitsOnSmoothBumpyTerrain) {
  expect_identical_on_random_rays(bumpy(300, 0.25), 13, 50000);
  expect_identical_on_random_rays(bumpy(97, 1.0), 14, 20000);  // coarse cells
}

TEST(HeightmapRayCasterReference, IdenticalHitsOnAPlaneWithTiesEverywhere) {
  // All heights equal: every max-height test is at its limit.
  const Heightmap flat(129, 65, 0.5, Eigen::Vector2d(-3.0, 7.0),
                       std::vector<float>(129U * 65U, 1.25F));
  expect_identical_on_random_rays(flat, 15, 20000);
}

TEST(HeightmapRayCasterReference, BatchIsIdenticalToSingleCasts) {
  const Heightmap hm = mars(3);
  const HeightmapRayCaster fast(hm);
  const ReferenceCaster ref(hm);
  engine::Rng rng(16);
  for (int frame = 0; frame < 20; ++frame) {
    // A 64 x 48 depth frame from a random pose (some origins below the surface).
    // One draw per statement (DESIGN.md), z first: the order GCC picked for the arguments.
    const double oz = hm.height_at(0, 0) + (frame == 3 ? -1.0 : rng.uniform(2, 30));
    const double oy = rng.uniform(-20, 20);
    const double ox = rng.uniform(-25, 25);
    const Eigen::Vector3d o(ox, oy, oz);
    const double yaw = rng.uniform(0, 6.283185307179586);
    const double pitch = rng.uniform(0.2, 1.2);
    const Eigen::Vector3d fwd(std::cos(yaw) * std::cos(pitch), std::sin(yaw) * std::cos(pitch),
                              -std::sin(pitch));
    const Eigen::Vector3d right = Eigen::Vector3d(std::sin(yaw), -std::cos(yaw), 0.0);
    const Eigen::Vector3d up = right.cross(fwd);
    std::vector<Eigen::Vector3d> dirs;
    for (int v = 0; v < 48; ++v) {
      for (int u = 0; u < 64; ++u) {
        dirs.push_back((fwd * 55.4 + right * (u - 31.5) - up * (v - 23.5)).normalized());
      }
    }
    std::vector<RayHit> hits(dirs.size());
    fast.cast_batch(o, dirs, 60.0, hits);
    for (std::size_t i = 0; i < dirs.size(); ++i) {
      ASSERT_TRUE(identical(hits[i], fast.cast(o, dirs[i], 60.0))) << frame << " " << i;
      ASSERT_TRUE(identical(hits[i], ref.cast(o, dirs[i], 60.0))) << frame << " " << i;
    }
  }
}

// Frames whose whole max range lies inside the grid (the caster then skips the xy clip), on a
// power-of-two cell size (it multiplies by the reciprocal) and on one that is not (it divides):
// hits identical to the reference's, which clips and divides everywhere.
TEST(HeightmapRayCasterReference, ShortRangeFramesInsideTheGridAreIdentical) {
  for (const Heightmap& hm : {mars(4), bumpy(161, 0.3)}) {
    const HeightmapRayCaster fast(hm);
    const ReferenceCaster ref(hm);
    engine::Rng rng(18);
    const Eigen::Vector2d mid = 0.5 * (hm.min_xy() + hm.max_xy());
    int hits = 0;
    for (int frame = 0; frame < 12; ++frame) {
      const double range = rng.uniform(4.0, 15.0);
      const double half =
          0.5 * std::min(hm.max_xy().x() - hm.min_xy().x(), hm.max_xy().y() - hm.min_xy().y());
      const double span = half - range - 1.0;
      ASSERT_GT(span, 0.0);
      const double oz = hm.height_at(mid.x(), mid.y()) + rng.uniform(1.0, 8.0);  // z, y, x
      const double oy = mid.y() + rng.uniform(-span, span);
      const double ox = mid.x() + rng.uniform(-span, span);
      const Eigen::Vector3d o(ox, oy, oz);
      std::vector<Eigen::Vector3d> dirs;
      for (int k = 0; k < 600; ++k) {
        const double dz = rng.uniform(-1, 0.2);  // z, y, x as above
        const double dy = rng.uniform(-1, 1);
        const double dx = rng.uniform(-1, 1);
        dirs.push_back(Eigen::Vector3d(dx, dy, dz).normalized());
      }
      dirs.emplace_back(0.0, 0.0, -1.0);  // zero x and y
      dirs.emplace_back(1.0, 0.0, -0.3);  // zero y
      dirs.emplace_back(0.0, 1.0, 0.0);   // level: zero z
      dirs.emplace_back(0.0, 0.0, 0.0);   // no direction: no hit
      dirs.emplace_back(std::nan(""), 0.0,
                        -1.0);  // not finite: no hit (605 rays, an odd last chunk)
      std::vector<RayHit> out(dirs.size());
      fast.cast_batch(o, dirs, range, out);
      for (std::size_t i = 0; i < dirs.size(); ++i) {
        ASSERT_TRUE(identical(out[i], ref.cast(o, dirs[i], range))) << frame << " " << i;
        ASSERT_TRUE(identical(out[i], fast.cast(o, dirs[i], range))) << frame << " " << i;
        hits += out[i].hit ? 1 : 0;
      }
    }
    EXPECT_GT(hits, 1000);  // the frames see terrain
  }
}

// Independent of the reference: a hit lies on the surface, and a dense march finds the ray
// above the surface everywhere before it (a missed earlier crossing would show).
TEST(HeightmapRayCasterReference, HitsAreTheFirstSurfaceCrossingOfADenseMarch) {
  const Heightmap hm = mars(5);
  const HeightmapRayCaster fast(hm);
  engine::Rng rng(17);
  int checked = 0;
  for (int k = 0; k < 2000; ++k) {
    const Ray r = random_ray(rng, hm);
    const RayHit h = fast.cast(r.o, r.d, r.range);
    if (!h.hit || h.distance == 0.0) continue;
    ++checked;
    // On the surface, or on the grid's side where a ray from outside enters below the surface
    // (the edge is a wall: the ray is below the terrain from its first point over the grid).
    const double ground = hm.height_at(h.point.x(), h.point.y());
    const bool on_side = h.point.x() == hm.min_xy().x() || h.point.x() == hm.max_xy().x() ||
                         h.point.y() == hm.min_xy().y() || h.point.y() == hm.max_xy().y();
    if (on_side && !hm.contains(r.o.x(), r.o.y())) {
      EXPECT_LE(h.point.z(), ground + 1e-6) << k;
    } else {
      EXPECT_NEAR(h.point.z(), ground, 1e-6) << k;
    }
    const Eigen::Vector3d d = r.d.normalized();
    const double step = 0.01;  // 1/25 of a cell
    for (double t = 0.0; t < h.distance - 1e-6; t += step) {
      const Eigen::Vector3d p = r.o + t * d;
      if (!hm.contains(p.x(), p.y())) continue;
      ASSERT_GT(p.z(), hm.height_at(p.x(), p.y()) - 1e-9) << k << " t " << t;
    }
  }
  EXPECT_GT(checked, 800);
}

}  // namespace
}  // namespace msh::terrain
