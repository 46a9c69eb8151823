#include "terrain/heightmap_ray_caster.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace msh::terrain {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

/// The ray's constants the patch solve needs.
struct RayConsts {
  double ox, oy, oz;  // origin [m]
  double dz;          // unit direction's z
  double du, dv;      // unit direction's x, y over the cell size
  double lox, loy;    // grid origin [m]
  double res;         // cell size [m]
  double inv_res;     // 1 / res, used instead of dividing when res is a power of two
  bool pow2;          // res is a power of two: x / res == x * inv_res exactly
};

// Ray z minus surface height in patch (i, j) over [ta, tb]: its first root, if any, in *t_hit.
// g(t) = oz + dz t - [h00 + bu u + bv v + e u v], u = u0 + du t, v = v0 + dv t. The hit depends
// only on the patch and the ray (the interval matters only for a root within rounding of its
// ends), so a traversal that finds the patch faster finds the same hit.
bool solve_patch(const Heightmap& hm, int i, int j, double ta, double tb, const RayConsts& r,
                 double* t_hit) {
  const double h00 = hm.cell(i, j);
  const double h10 = hm.cell(i + 1, j);
  const double h01 = hm.cell(i, j + 1);
  const double h11 = hm.cell(i + 1, j + 1);
  const double res = r.res;
  const double u0 =
      r.pow2 ? (r.ox - (r.lox + i * res)) * r.inv_res : (r.ox - (r.lox + i * res)) / res;
  const double v0 =
      r.pow2 ? (r.oy - (r.loy + j * res)) * r.inv_res : (r.oy - (r.loy + j * res)) / res;
  const double du = r.du;
  const double dv = r.dv;
  const double e = h00 - h10 - h01 + h11;
  const double bu = h10 - h00;
  const double bv = h01 - h00;
  const double qa = -e * du * dv;
  const double qb = r.dz - bu * du - bv * dv - e * (u0 * dv + v0 * du);
  const double qc = r.oz - h00 - bu * u0 - bv * v0 - e * u0 * v0;
  auto g = [&](double t) { return qc + t * (qb + t * qa); };
  if (g(ta) <= 0.0) {
    *t_hit = ta;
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
      const double ra = q / qa;
      const double rb = q != 0.0 ? qc / q : kInf;
      const double r1 = rb < ra ? rb : ra;  // the smaller root first
      const double r2 = rb < ra ? ra : rb;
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
    *t_hit = std::clamp(root, ta, tb);
    return true;
  }
  if (g(tb) <= 0.0) {  // rounding put the root just outside: bisect
    double a = ta;
    double b = tb;
    for (int k = 0; k < 60; ++k) {
      const double mid = 0.5 * (a + b);
      (g(mid) > 0.0 ? a : b) = mid;
    }
    *t_hit = b;
    return true;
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

// Two doubles in one register (SSE2 on x86-64, NEON on aarch64).
using V2 = double __attribute__((vector_size(16)));
using V2L = long long __attribute__((vector_size(16)));

void store2(double* dst, V2 v) {
  dst[0] = v[0];
  dst[1] = v[1];
}

// clip() with lo - o and hi - o given.
bool clip_rel(double lo_rel, double hi_rel, double d, double& t0, double& t1) {
  if (d == 0.0) return lo_rel <= 0.0 && hi_rel >= 0.0;
  double a = lo_rel / d;
  double b = hi_rel / d;
  if (a > b) std::swap(a, b);
  t0 = std::max(t0, a);
  t1 = std::min(t1, b);
  return t0 <= t1;
}

// floor(x) clamped to [lo, hi], for 0 <= lo <= hi (truncation is floor there).
int floor_clamp(double x, int lo, int hi) {
  return static_cast<int>(std::clamp(x, static_cast<double>(lo), static_cast<double>(hi)));
}

/// A ray's constants of the cell walk in a block (traverse's, for walk_block).
struct CellWalk {
  RayConsts rc;
  const Heightmap* hm;
  const float* cell_max;  // HeightmapRayCaster::cell_max_
  int pc;                 // patch columns (the stride of cell_max)
  double dx, dy;          // unit direction's x, y
  double ix, iy, iz;      // 1 / the unit direction's components (infinity for a zero one)
  double ox0, oy0;        // origin from the grid's corner [m]
  double eps;             // slack of the max-height tests [m]
  double cdtx, cdty;      // ray parameter across a cell's column, row
  int sx, sy;             // column and row steps
  int ex, ey;             // a column is left through its boundary i + ex, a row through j + ey
  bool down;              // dz < 0
};

/// The walk's constants of the ray rc whose unit direction is (dx, dy, rc.dz), with the
/// reciprocals ix, iy, iz of its components (infinity for a zero one).
CellWalk cell_walk(const RayConsts& rc, const Heightmap& hm, const float* cell_max, double dx,
                   double dy, double ix, double iy, double iz, double eps) {
  CellWalk w;
  w.rc = rc;
  w.hm = &hm;
  w.cell_max = cell_max;
  w.pc = hm.cols() - 1;
  w.dx = dx;
  w.dy = dy;
  w.ix = ix;
  w.iy = iy;
  w.iz = iz;
  w.ox0 = rc.ox - rc.lox;
  w.oy0 = rc.oy - rc.loy;
  w.eps = eps;
  w.cdtx = rc.res * std::abs(ix);
  w.cdty = rc.res * std::abs(iy);
  w.sx = dx > 0.0 ? 1 : -1;
  w.sy = dy > 0.0 ? 1 : -1;
  w.ex = dx > 0.0 ? 1 : 0;
  w.ey = dy > 0.0 ? 1 : 0;
  w.down = rc.dz < 0.0;
  return w;
}

/// The cells of the block [c_lo, c_lo + c_n) x [r_lo, r_lo + r_n) along [ta, tb], whose max
/// height is bmax: the first hit in *t_hit, or false. The ray is above all of them until it
/// comes down to the block's max: start in the cell it is in then, from where it entered that
/// cell.
bool walk_block(const CellWalk& w, int c_lo, int c_n, int r_lo, int r_n, double ta, double tb,
                double bmax, double* t_hit) {
  const RayConsts& rc = w.rc;
  const double res = rc.res;
  const double ts = w.down ? std::max(ta, (bmax + w.eps - rc.oz) * w.iz) : ta;
  const double tm = 0.5 * (ts + std::min(tb, ts + 1e-9 * res + 1e-12));
  int i = floor_clamp((w.ox0 + tm * w.dx) * rc.inv_res, c_lo, c_lo + c_n - 1);
  int j = floor_clamp((w.oy0 + tm * w.dy) * rc.inv_res, r_lo, r_lo + r_n - 1);
  const double tx0 = (rc.lox + (i + 1 - w.ex) * res - rc.ox) * w.ix;  // entry of column i
  const double ty0 = (rc.loy + (j + 1 - w.ey) * res - rc.oy) * w.iy;  // entry of row j
  double tx = w.dx != 0.0 ? (rc.lox + (i + w.ex) * res - rc.ox) * w.ix : kInf;
  double ty = w.dy != 0.0 ? (rc.loy + (j + w.ey) * res - rc.oy) * w.iy : kInf;
  // Without a jump the cell is entered at ta exactly (ta can be the hit: a ray entering
  // the grid below the surface); after one, the ray is above the surface there.
  double ca = ta;
  if (ts > ta) {
    if (w.dx != 0.0) ca = std::max(ca, tx0);
    if (w.dy != 0.0) ca = std::max(ca, ty0);
    ca = std::min(ca, tb);
  }
  for (;;) {
    const double cb = std::max(ca, std::min(std::min(tx, ty), tb));
    const double zc = rc.oz + rc.dz * (w.down ? cb : ca);
    if (!(zc > w.eps + w.cell_max[static_cast<std::size_t>(j) * static_cast<std::size_t>(w.pc) +
                                  static_cast<std::size_t>(i)]) &&
        solve_patch(*w.hm, i, j, ca, cb, rc, t_hit)) {
      return true;
    }
    if (cb >= tb) return false;
    ca = cb;
    if (tx <= ty) {
      i += w.sx;
      tx += w.cdtx;
      if (static_cast<unsigned>(i - c_lo) >= static_cast<unsigned>(c_n)) return false;
    } else {
      j += w.sy;
      ty += w.cdty;
      if (static_cast<unsigned>(j - r_lo) >= static_cast<unsigned>(r_n)) return false;
    }
  }
}

/// The origin's and the grid's constants of cast_batch's set-up pass.
struct BatchConsts {
  double lox, loy;          // grid corner [m]
  double ox, oy;            // origin [m]
  double ox0, oy0;          // origin from the grid corner [m]
  double bs;                // block size [m]
  double step_c1;           // 1e-9 * bs
  double max_bi, max_bj;    // last block column, row
  double slab_lo, slab_hi;  // Origin::slab_lo, slab_hi
  double t_max;             // max range
  double inv_block;         // 1 / bs
};

constexpr std::size_t kChunk = 64;  // even

/// The set-ups of a chunk of rays, one array per quantity.
struct ChunkSetUp {
  alignas(16) double len[kChunk];
  alignas(16) double ux[kChunk];  // unit direction
  alignas(16) double uy[kChunk];
  alignas(16) double uz[kChunk];
  alignas(16) double ix[kChunk];  // its reciprocals, or infinity
  alignas(16) double iy[kChunk];
  alignas(16) double iz[kChunk];
  alignas(16) double ta[kChunk];  // the parameter interval
  alignas(16) double tb[kChunk];
  alignas(16) double btxs[kChunk];  // BlockStart
  alignas(16) double btys[kChunk];
  int bi[kChunk];
  int bj[kChunk];
};

/// clip_rel(slab_lo, slab_hi, dz, t0 = 0, t1 = max_range) of two rays into [*t0v, *t1v]; a zero
/// dz gets [0, max_range], its slab test is decided in the second pass.
void slab_pair(const BatchConsts& b, V2 dz, V2* t0v, V2* t1v) {
  const V2 zero = {0.0, 0.0};
  const V2 va = V2{b.slab_lo, b.slab_lo} / dz;
  const V2 vb = V2{b.slab_hi, b.slab_hi} / dz;
  const auto swap = va > vb;
  const V2 a2 = swap ? vb : va;
  const V2 b2 = swap ? va : vb;
  const V2 tmax = {b.t_max, b.t_max};
  const V2 v0 = zero < a2 ? a2 : zero;  // std::max(0.0, a2)
  const V2 v1 = b2 < tmax ? b2 : tmax;  // std::min(t_max, b2)
  *t0v = dz == zero ? zero : v0;
  *t1v = dz == zero ? tmax : v1;
}

/// block_start() of rays k and k + 1, both lanes at once, into s.
void block_start_pair(const BatchConsts& b, V2 t0v, V2 t1v, V2 dx, V2 dy, V2 vix, V2 viy,
                      std::size_t k, ChunkSetUp* s) {
  const V2 zero = {0.0, 0.0};
  const V2 inf = {kInf, kInf};
  const V2 near = (t0v + V2{b.step_c1, b.step_c1}) + V2{1e-12, 1e-12};
  const V2 tm = V2{0.5, 0.5} * (t0v + (near < t1v ? near : t1v));
  const V2 fx = (V2{b.ox0, b.ox0} + tm * dx) * V2{b.inv_block, b.inv_block};
  const V2 fy = (V2{b.oy0, b.oy0} + tm * dy) * V2{b.inv_block, b.inv_block};
  const V2 hx = {b.max_bi, b.max_bi};
  const V2 hy = {b.max_bj, b.max_bj};
  // std::clamp(f, 0, h) for every number; the NaN lane of a zero-length or non-finite
  // direction (dropped below) becomes 0 too, so that the conversion is defined.
  const V2 cx = fx >= zero ? (hx < fx ? hx : fx) : zero;
  const V2 cy = fy >= zero ? (hy < fy ? hy : fy) : zero;
  const V2L vbi = __builtin_convertvector(cx, V2L);  // truncation, as static_cast<int>
  const V2L vbj = __builtin_convertvector(cy, V2L);
  const V2L one = {1, 1};
  const V2L nil = {0, 0};
  const V2 ex = __builtin_convertvector(vbi + (dx > zero ? one : nil), V2);
  const V2 ey = __builtin_convertvector(vbj + (dy > zero ? one : nil), V2);
  const V2 vbs = {b.bs, b.bs};
  const V2 btx = dx != zero ? ((V2{b.lox, b.lox} + ex * vbs) - V2{b.ox, b.ox}) * vix : inf;
  const V2 bty = dy != zero ? ((V2{b.loy, b.loy} + ey * vbs) - V2{b.oy, b.oy}) * viy : inf;
  s->bi[k] = static_cast<int>(vbi[0]);
  s->bi[k + 1] = static_cast<int>(vbi[1]);
  s->bj[k] = static_cast<int>(vbj[0]);
  s->bj[k + 1] = static_cast<int>(vbj[1]);
  store2(s->btxs + k, btx);
  store2(s->btys + k, bty);
}

/// The set-ups of the m rays of dir, two at a time in GCC vector types (SSE2 / NEON lanes: the
/// same IEEE operations as scalar code, so the same values). The divisions are done whatever
/// their operands (a zero component gives an infinity or a NaN that the selects drop), where
/// cast_from divides only when it uses the result. An odd last ray fills both lanes; the arrays
/// have room for it.
void set_up_chunk(const BatchConsts& b, const Eigen::Vector3d* dir, std::size_t m, ChunkSetUp* s) {
  for (std::size_t k = 0; k < m; ++k)
    s->len[k] = dir[k].norm();
  for (std::size_t k = 0; k < m; k += 2) {
    const std::size_t k1 = std::min(k + 1, m - 1);
    const V2 x = {dir[k].x(), dir[k1].x()};
    const V2 y = {dir[k].y(), dir[k1].y()};
    const V2 z = {dir[k].z(), dir[k1].z()};
    const V2 l = {s->len[k], s->len[k1]};
    const V2 zero = {0.0, 0.0};
    const V2 inf = {kInf, kInf};
    const V2 dx = x / l;
    const V2 dy = y / l;
    const V2 dz = z / l;
    const V2 vix = dx != zero ? l / x : inf;
    const V2 viy = dy != zero ? l / y : inf;
    const V2 viz = dz != zero ? l / z : inf;
    store2(s->ux + k, dx);
    store2(s->uy + k, dy);
    store2(s->uz + k, dz);
    store2(s->ix + k, vix);
    store2(s->iy + k, viy);
    store2(s->iz + k, viz);
    V2 t0v;
    V2 t1v;
    slab_pair(b, dz, &t0v, &t1v);
    store2(s->ta + k, t0v);
    store2(s->tb + k, t1v);
    block_start_pair(b, t0v, t1v, dx, dy, vix, viy, k, s);
  }
}

}  // namespace

HeightmapRayCaster::HeightmapRayCaster(const Heightmap& heightmap) : heightmap_(heightmap) {
  const int cols = heightmap_.cols();
  const int rows = heightmap_.rows();
  const Eigen::Vector2d range = heightmap_.height_range();
  z_min_ = range.x();
  z_max_ = range.y();
  eps_ = 1e-6 * (1.0 + std::max(std::abs(z_min_), std::abs(z_max_)));
  inv_res_ = 1.0 / heightmap_.resolution();
  // A power-of-two cell size (0.25, 0.5, 1 m...): dividing by it and multiplying by its
  // reciprocal are the same correctly rounded operation, so the caster multiplies.
  int exponent = 0;
  pow2_res_ = std::frexp(heightmap_.resolution(), &exponent) == 0.5;
  inv_block_ = 1.0 / (kBlock * heightmap_.resolution());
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
      float& b =
          block_max_[static_cast<std::size_t>(r / kBlock) * static_cast<std::size_t>(block_cols_) +
                     static_cast<std::size_t>(c / kBlock)];
      b = std::max(b, cell_max_[static_cast<std::size_t>(r) * static_cast<std::size_t>(cols - 1) +
                                static_cast<std::size_t>(c)]);
    }
  }
}

HeightmapRayCaster::Origin HeightmapRayCaster::prepare(const Eigen::Vector3d& origin,
                                                       double max_range) const {
  Origin o;
  o.p = origin;
  o.max_range = max_range;
  o.valid = origin.allFinite() && max_range >= 0.0;
  // Inside the grid (the ray's parameter interval then starts at 0) and below the surface.
  o.below = o.valid && heightmap_.contains(origin.x(), origin.y()) &&
            origin.z() <= heightmap_.height_at(origin.x(), origin.y());
  // The origin's max_range square strictly inside the grid: clipping a unit-direction ray to
  // the grid's xy extent leaves [0, max_range] unchanged (the exit parameters are farther than
  // max_range), so cast_from skips those four divisions. The margin covers a unit vector's
  // components rounding a hair above 1.
  const Eigen::Vector2d lo = heightmap_.min_xy();
  const Eigen::Vector2d hi = heightmap_.max_xy();
  const double reach = max_range * (1.0 + 1e-9) + 1e-9;
  o.inside = o.valid && origin.x() - lo.x() > reach && hi.x() - origin.x() > reach &&
             origin.y() - lo.y() > reach && hi.y() - origin.y() > reach;
  // The slab's ends relative to the origin, as clip() forms them.
  o.slab_lo = (z_min_ - eps_) - origin.z();
  o.slab_hi = (z_max_ + eps_) - origin.z();
  return o;
}

RayHit HeightmapRayCaster::cast(const Eigen::Vector3d& origin, const Eigen::Vector3d& direction,
                                double max_range) const {
  return cast_from(prepare(origin, max_range), direction);
}

void HeightmapRayCaster::cast_batch(const Eigen::Vector3d& origin,
                                    std::span<const Eigen::Vector3d> directions, double max_range,
                                    std::span<RayHit> hits) const {
  const Origin o = prepare(origin, max_range);
  if (!o.inside || o.below) {
    for (std::size_t i = 0; i < directions.size(); ++i)
      hits[i] = cast_from(o, directions[i]);
    return;
  }
  // The common case (a camera frame over the grid, above the surface): every ray's set-up of
  // cast_from — length, unit direction, reciprocals, the slab clip, the first block — in one
  // branch-free pass over a chunk of rays, two rays at a time, whose divisions overlap; then
  // the traversals. The same operations as cast_from, so the same hits (tested).
  const Eigen::Vector2d lo = heightmap_.min_xy();
  BatchConsts b;
  b.lox = lo.x();
  b.loy = lo.y();
  b.ox = origin.x();
  b.oy = origin.y();
  b.ox0 = b.ox - b.lox;
  b.oy0 = b.oy - b.loy;
  b.bs = kBlock * heightmap_.resolution();
  b.step_c1 = 1e-9 * b.bs;
  b.max_bi = static_cast<double>(block_cols_ - 1);
  b.max_bj = static_cast<double>(block_rows_ - 1);
  b.slab_lo = o.slab_lo;
  b.slab_hi = o.slab_hi;
  b.t_max = o.max_range;
  b.inv_block = inv_block_;
  ChunkSetUp s;
  for (std::size_t start = 0; start < directions.size(); start += kChunk) {
    const std::size_t m = std::min(kChunk, directions.size() - start);
    set_up_chunk(b, directions.data() + start, m, &s);
    for (std::size_t k = 0; k < m; ++k) {
      const double l = s.len[k];
      RayHit& out = hits[start + k];
      if (!(l > 0.0) || !std::isfinite(l)) {
        out = RayHit{};
        continue;
      }
      const double t0 = s.ta[k];
      const double t1 = s.tb[k];
      if (s.uz[k] == 0.0 ? !(b.slab_lo <= 0.0 && b.slab_hi >= 0.0) : !(t0 <= t1)) {
        out = RayHit{};
        continue;
      }
      out = traverse(o, Eigen::Vector3d(s.ux[k], s.uy[k], s.uz[k]), s.ix[k], s.iy[k], s.iz[k], t0,
                     t1, BlockStart{s.bi[k], s.bj[k], s.btxs[k], s.btys[k]});
    }
  }
}

RayHit HeightmapRayCaster::cast_from(const Origin& org, const Eigen::Vector3d& direction) const {
  RayHit none;
  const double len = direction.norm();
  if (!(len > 0.0) || !std::isfinite(len) || !org.valid) return none;
  const Eigen::Vector3d& origin = org.p;
  const Eigen::Vector3d d = direction / len;
  const Heightmap& hm = heightmap_;
  const Eigen::Vector2d lo = hm.min_xy();
  const Eigen::Vector2d hi = hm.max_xy();
  const double ox = origin.x();
  const double oy = origin.y();
  const double dx = d.x();
  const double dy = d.y();
  const double dz = d.z();
  // 1 / d for the traversal (cell and block boundaries), never for the hit itself.
  const double ix = dx != 0.0 ? len / direction.x() : kInf;
  const double iy = dy != 0.0 ? len / direction.y() : kInf;
  const double iz = dz != 0.0 ? len / direction.z() : kInf;

  // The ray's interval: with divisions, as these ends can be the hit (a ray entering the grid
  // below the surface hits at its entry).
  double t0 = 0.0;
  double t1 = org.max_range;
  if (!org.inside &&
      (!clip(ox, dx, lo.x(), hi.x(), t0, t1) || !clip(oy, dy, lo.y(), hi.y(), t0, t1))) {
    return none;
  }
  // Below the surface at the first point inside the grid: hit there.
  if (t0 == 0.0 && org.below) return RayHit{origin, 0.0, true};
  // Only the slab z_min <= z <= z_max can hold a hit.
  if (!clip_rel(org.slab_lo, org.slab_hi, dz, t0, t1)) return none;
  return traverse(org, d, ix, iy, iz, t0, t1, block_start(org, d, ix, iy, t0, t1));
}

HeightmapRayCaster::BlockStart HeightmapRayCaster::block_start(const Origin& org,
                                                               const Eigen::Vector3d& d, double ix,
                                                               double iy, double t0,
                                                               double t1) const {
  // The block just after t0 and the parameters at which the ray leaves its column and row.
  const Eigen::Vector2d lo = heightmap_.min_xy();
  const double bs = kBlock * heightmap_.resolution();
  const double dx = d.x();
  const double dy = d.y();
  const int ex = dx > 0.0 ? 1 : 0;
  const int ey = dy > 0.0 ? 1 : 0;
  const double tm = 0.5 * (t0 + std::min(t1, t0 + 1e-9 * bs + 1e-12));
  BlockStart b;
  b.bi = floor_clamp((org.p.x() - lo.x() + tm * dx) * inv_block_, 0, block_cols_ - 1);
  b.bj = floor_clamp((org.p.y() - lo.y() + tm * dy) * inv_block_, 0, block_rows_ - 1);
  b.btx = dx != 0.0 ? (lo.x() + (b.bi + ex) * bs - org.p.x()) * ix : kInf;
  b.bty = dy != 0.0 ? (lo.y() + (b.bj + ey) * bs - org.p.y()) * iy : kInf;
  return b;
}

RayHit HeightmapRayCaster::traverse(const Origin& org, const Eigen::Vector3d& d, double ix,
                                    double iy, double iz, double t0, double t1,
                                    const BlockStart& start) const {
  RayHit none;  // not const: returned by value, it can be moved
  const Eigen::Vector3d& origin = org.p;
  const Heightmap& hm = heightmap_;
  const double res = hm.resolution();
  const Eigen::Vector2d lo = hm.min_xy();
  const double oz = origin.z();
  const double dx = d.x();
  const double dy = d.y();
  const double dz = d.z();
  const double eps = eps_;
  const bool pow2 = pow2_res_;
  // The unit direction's x, y over the cell size (RayConsts).
  const double du = pow2 ? dx * inv_res_ : dx / res;
  const double dv = pow2 ? dy * inv_res_ : dy / res;
  const RayConsts rc{origin.x(), origin.y(), oz, dz, du, dv, lo.x(), lo.y(), res, inv_res_, pow2};
  const CellWalk walk = cell_walk(rc, hm, cell_max_.data(), dx, dy, ix, iy, iz, eps);
  const bool down = walk.down;
  const int sx = walk.sx;
  const int sy = walk.sy;
  const int pc = walk.pc;
  const int pr = hm.rows() - 1;
  const int bc = block_cols_;
  const int br = block_rows_;
  const double bs = kBlock * res;
  const double bdtx = bs * std::abs(ix);
  const double bdty = bs * std::abs(iy);

  // Blocks along [t0, t1], from the start block_start() (or cast_batch's pass) found.
  int bi = start.bi;
  int bj = start.bj;
  double btx = start.btx;
  double bty = start.bty;
  double ta = t0;
  for (;;) {
    const double tb = std::max(ta, std::min(std::min(btx, bty), t1));
    // Lowest ray z over the block's interval against the block's max height.
    const double zb = oz + dz * (down ? tb : ta);
    const double bmax = block_max_[static_cast<std::size_t>(bj) * static_cast<std::size_t>(bc) +
                                   static_cast<std::size_t>(bi)];
    double t_hit = 0.0;
    if (!(zb > eps + bmax)) {
      const int c_lo = bi * kBlock;
      const int r_lo = bj * kBlock;
      if (walk_block(walk, c_lo, std::min(kBlock, pc - c_lo), r_lo, std::min(kBlock, pr - r_lo), ta,
                     tb, bmax, &t_hit)) {
        return RayHit{origin + t_hit * d, t_hit, true};
      }
    }
    if (tb >= t1) return none;
    ta = tb;
    if (btx <= bty) {
      bi += sx;
      btx += bdtx;
      if (static_cast<unsigned>(bi) >= static_cast<unsigned>(bc)) return none;
    } else {
      bj += sy;
      bty += bdty;
      if (static_cast<unsigned>(bj) >= static_cast<unsigned>(br)) return none;
    }
  }
}

}  // namespace msh::terrain
