#include "terrain/octree_terrain.hpp"

#include <octomap/OcTree.h>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <limits>
#include <stdexcept>
#include <string>
#include <vector>

#include "config/input_error.hpp"
#include "engine/trace.hpp"
#include "terrain/grid_dda.hpp"

namespace msh::terrain {

struct OctreeTerrain::Impl {
  explicit Impl(double res) : tree(res) {}
  octomap::OcTree tree;
  Eigen::Vector3d bb_min = Eigen::Vector3d::Zero();
  Eigen::Vector3d bb_max = Eigen::Vector3d::Zero();
  // Acceleration for cast(): the top of the highest occupied voxel in each block of
  // kBlock x kBlock voxel columns, so rays skip the empty space above the terrain.
  static constexpr int kBlock = 4;
  Eigen::Vector2d block_origin = Eigen::Vector2d::Zero();  // xy of block (0, 0)'s min corner
  int block_cols = 0;
  int block_rows = 0;
  std::vector<float> block_top;

  void init_blocks() {
    const double s = kBlock * tree.getResolution();
    block_origin = bb_min.head<2>();
    block_cols = std::max(1, static_cast<int>(std::ceil((bb_max.x() - bb_min.x()) / s - 1e-9)));
    block_rows = std::max(1, static_cast<int>(std::ceil((bb_max.y() - bb_min.y()) / s - 1e-9)));
    block_top.assign(static_cast<std::size_t>(block_cols) * static_cast<std::size_t>(block_rows),
                     -std::numeric_limits<float>::infinity());
  }
  // Raises the tops of the blocks under the xy square [x0, x1] x [y0, y1] to z_top.
  void raise(double x0, double x1, double y0, double y1, double z_top) {
    const double s = kBlock * tree.getResolution();
    const double eps = 1e-6 * tree.getResolution();
    const int i0 = std::clamp(static_cast<int>(std::floor((x0 + eps - block_origin.x()) / s)), 0,
                              block_cols - 1);
    const int i1 = std::clamp(static_cast<int>(std::floor((x1 - eps - block_origin.x()) / s)), 0,
                              block_cols - 1);
    const int j0 = std::clamp(static_cast<int>(std::floor((y0 + eps - block_origin.y()) / s)), 0,
                              block_rows - 1);
    const int j1 = std::clamp(static_cast<int>(std::floor((y1 - eps - block_origin.y()) / s)), 0,
                              block_rows - 1);
    for (int j = j0; j <= j1; ++j) {
      for (int i = i0; i <= i1; ++i) {
        float& b = block_top[static_cast<std::size_t>(j) * static_cast<std::size_t>(block_cols) +
                             static_cast<std::size_t>(i)];
        b = std::max(b, static_cast<float>(z_top));
      }
    }
  }
  // From the tree itself (after loading a .bt): every occupied leaf raises its blocks.
  void blocks_from_leaves() {
    init_blocks();
    for (auto it = tree.begin_leafs(), end = tree.end_leafs(); it != end; ++it) {
      if (!tree.isNodeOccupied(*it)) continue;
      const double h = 0.5 * it.getSize();
      raise(it.getX() - h, it.getX() + h, it.getY() - h, it.getY() + h, it.getZ() + h);
    }
  }

  void update_bounds() {
    double x = 0;
    double y = 0;
    double z = 0;
    const octomap::OcTree& t = tree;
    t.getMetricMin(x, y, z);
    bb_min = Eigen::Vector3d(x, y, z);
    t.getMetricMax(x, y, z);
    bb_max = Eigen::Vector3d(x, y, z);
  }
};

OctreeTerrain::OctreeTerrain(std::unique_ptr<Impl> impl) : impl_(std::move(impl)) {}
OctreeTerrain::~OctreeTerrain() = default;

namespace {

// Min and max of the bilinear surface over [x0, x1] x [y0, y1]. Restricted to an axis-aligned
// line the surface is piecewise linear with breaks on grid lines, and a bilinear patch has no
// interior extremum, so the extremes lie on the corners, on the rectangle edges where grid
// lines cross them, or on grid nodes inside: all in {x0, grid xs, x1} x {y0, grid ys, y1}.
void surface_range(const Heightmap& hm, double x0, double x1, double y0, double y1, double* zmin,
                   double* zmax) {
  const double res = hm.resolution();
  const Eigen::Vector2d& o = hm.origin();
  double xs[64];
  double ys[64];
  int nx = 0;
  int ny = 0;
  xs[nx++] = x0;
  for (int c = static_cast<int>(std::ceil((x0 - o.x()) / res)); nx < 63; ++c) {
    const double x = o.x() + c * res;
    if (x >= x1) break;
    if (x > x0) xs[nx++] = x;
  }
  xs[nx++] = x1;
  ys[ny++] = y0;
  for (int r = static_cast<int>(std::ceil((y0 - o.y()) / res)); ny < 63; ++r) {
    const double y = o.y() + r * res;
    if (y >= y1) break;
    if (y > y0) ys[ny++] = y;
  }
  ys[ny++] = y1;
  double lo = std::numeric_limits<double>::infinity();
  double hi = -lo;
  for (int j = 0; j < ny; ++j) {
    for (int i = 0; i < nx; ++i) {
      const double z = hm.height_at(xs[i], ys[j]);
      lo = std::min(lo, z);
      hi = std::max(hi, z);
    }
  }
  *zmin = lo;
  *zmax = hi;
}

void check_params(const Heightmap& hm, const OctreeParams& p) {
  if (!(p.resolution > 0.0) || !std::isfinite(p.resolution)) {
    throw std::invalid_argument("OctreeTerrain: resolution must be positive");
  }
  if (p.extra_depth_voxels < 0 || p.extra_depth_voxels > 1000) {
    throw std::invalid_argument("OctreeTerrain: extra_depth_voxels must be in [0, 1000]");
  }
  // OctoMap keys are 16-bit, centred on 0: coordinates must stay within +-32767 voxels.
  const double lim = 32767.0 * p.resolution;
  const Eigen::Vector2d lo = hm.min_xy();
  const Eigen::Vector2d hi = hm.max_xy();
  const Eigen::Vector2d zr = hm.height_range();
  if (std::abs(lo.x()) >= lim || std::abs(lo.y()) >= lim || std::abs(hi.x()) >= lim ||
      std::abs(hi.y()) >= lim || std::abs(zr.x()) >= lim || std::abs(zr.y()) >= lim) {
    throw std::invalid_argument("OctreeTerrain: the map does not fit an OcTree at " +
                                std::to_string(p.resolution) + " m (limit +-" +
                                std::to_string(lim) + " m per axis)");
  }
}

}  // namespace

std::unique_ptr<OctreeTerrain> OctreeTerrain::build(const Heightmap& hm, const OctreeParams& p) {
  check_params(hm, p);
  auto impl = std::make_unique<Impl>(p.resolution);
  octomap::OcTree& tree = impl->tree;
  const double res = p.resolution;
  const Eigen::Vector2d lo = hm.min_xy();
  const Eigen::Vector2d hi = hm.max_xy();
  const octomap::key_type kx0 = tree.coordToKey(lo.x());
  const octomap::key_type kx1 = tree.coordToKey(hi.x());
  const octomap::key_type ky0 = tree.coordToKey(lo.y());
  const octomap::key_type ky1 = tree.coordToKey(hi.y());
  auto edge = [&](int k, double side) {
    return tree.keyToCoord(static_cast<octomap::key_type>(k)) + side * 0.5 * res;
  };
  impl->bb_min = Eigen::Vector3d(edge(kx0, -1.0), edge(ky0, -1.0), 0.0);
  impl->bb_max = Eigen::Vector3d(edge(kx1, 1.0), edge(ky1, 1.0), 0.0);
  impl->init_blocks();  // block (i, j) holds key columns kx0 + kBlock i .., ky0 + kBlock j ..
  // Each voxel is set straight to the clamped "occupied" log-odds (a DEM is certain), lazily:
  // inner nodes are updated once at the end.
  const float occupied = tree.getClampingThresMaxLog();
  int kz_lo = std::numeric_limits<int>::max();
  int kz_hi = std::numeric_limits<int>::min();
  // Visit columns in 16 x 16 tiles: neighbouring keys share most of their path in the tree.
  constexpr int kTile = 16;
  for (int ty = ky0; ty <= ky1; ty += kTile) {
    for (int tx = kx0; tx <= kx1; tx += kTile) {
      for (int ky = ty; ky < std::min<int>(ty + kTile, ky1 + 1); ++ky) {
        const double cy = tree.keyToCoord(static_cast<octomap::key_type>(ky));
        const double y0 = std::max(lo.y(), cy - 0.5 * res);
        const double y1 = std::min(hi.y(), cy + 0.5 * res);
        for (int kx = tx; kx < std::min<int>(tx + kTile, kx1 + 1); ++kx) {
          const double cx = tree.keyToCoord(static_cast<octomap::key_type>(kx));
          const double x0 = std::max(lo.x(), cx - 0.5 * res);
          const double x1 = std::min(hi.x(), cx + 0.5 * res);
          double zmin = 0.0;
          double zmax = 0.0;
          surface_range(hm, x0, x1, y0, y1, &zmin, &zmax);
          const int kz_top = tree.coordToKey(zmax);
          const int kz_bot = tree.coordToKey(zmin) - p.extra_depth_voxels;
          for (int kz = kz_top; kz >= kz_bot; --kz) {
            tree.setNodeValue(octomap::OcTreeKey(static_cast<octomap::key_type>(kx),
                                                 static_cast<octomap::key_type>(ky),
                                                 static_cast<octomap::key_type>(kz)),
                              occupied, true);
          }
          float& block = impl->block_top[static_cast<std::size_t>((ky - ky0) / Impl::kBlock) *
                                             static_cast<std::size_t>(impl->block_cols) +
                                         static_cast<std::size_t>((kx - kx0) / Impl::kBlock)];
          block = std::max(block, static_cast<float>(edge(kz_top, 1.0)));
          kz_lo = std::min(kz_lo, kz_bot);
          kz_hi = std::max(kz_hi, kz_top);
        }
      }
    }
  }
  tree.updateInnerOccupancy();
  tree.prune();
  // Bounds from the keys we set (OctoMap's getMetricMin/Max const walk the whole tree).
  impl->bb_min.z() = edge(kz_lo, -1.0);
  impl->bb_max.z() = edge(kz_hi, 1.0);
  return std::unique_ptr<OctreeTerrain>(new OctreeTerrain(std::move(impl)));
}

std::uint64_t OctreeTerrain::cache_key(const Heightmap& hm, const OctreeParams& p) {
  engine::Fnv1a64 h;
  h.str("msh.terrain.octree.v1");
  h.i64(hm.cols());
  h.i64(hm.rows());
  h.f64(hm.resolution());
  h.f64(hm.origin().x());
  h.f64(hm.origin().y());
  h.bytes(hm.data().data(), hm.data().size() * sizeof(float));
  h.f64(p.resolution);
  h.i64(p.extra_depth_voxels);
  return h.value();
}

std::unique_ptr<OctreeTerrain> OctreeTerrain::load_bt(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw config::InputError(path.string() + ": cannot open OctoMap file");
  // Check the header ourselves: OctoMap prints its own complaints to stderr.
  std::string first;
  std::getline(in, first);
  if (first.rfind("# Octomap OcTree binary file", 0) != 0) {
    throw config::InputError(path.string() + ": not an OctoMap binary (.bt) file (bad header)");
  }
  in.seekg(0);
  auto impl = std::make_unique<Impl>(0.1);
  if (!impl->tree.readBinary(in) || impl->tree.size() == 0) {
    throw config::InputError(path.string() + ": not a valid OctoMap binary (.bt) file");
  }
  impl->update_bounds();
  impl->blocks_from_leaves();
  return std::unique_ptr<OctreeTerrain>(new OctreeTerrain(std::move(impl)));
}

std::unique_ptr<OctreeTerrain> OctreeTerrain::load_or_build(const Heightmap& hm,
                                                            const OctreeParams& p,
                                                            const std::filesystem::path& cache_dir,
                                                            bool* from_cache) {
  check_params(hm, p);
  const std::filesystem::path file =
      cache_dir / ("terrain_" + engine::digest_hex(cache_key(hm, p)) + ".bt");
  if (std::filesystem::exists(file)) {
    try {
      auto t = load_bt(file);
      if (std::abs(t->resolution() - p.resolution) < 1e-12) {
        if (from_cache) *from_cache = true;
        return t;
      }
    } catch (const std::runtime_error&) {
      // A corrupt cache entry is rebuilt and overwritten below.
    }
  }
  auto t = build(hm, p);
  std::filesystem::create_directories(cache_dir);
  t->write_bt(file);
  if (from_cache) *from_cache = false;
  return t;
}

void OctreeTerrain::write_bt(const std::filesystem::path& path) const {
  std::filesystem::path tmp = path;
  tmp += ".tmp";
  {
    std::ofstream out(tmp, std::ios::binary | std::ios::trunc);
    if (!out || !impl_->tree.writeBinaryConst(out) || !out.flush()) {
      throw std::runtime_error(path.string() + ": cannot write OctoMap file");
    }
  }
  std::filesystem::rename(tmp, path);
}

RayHit OctreeTerrain::cast(const Eigen::Vector3d& origin, const Eigen::Vector3d& direction,
                           double max_range) const {
  RayHit none;
  const double len = direction.norm();
  if (!(len > 0.0) || !std::isfinite(len) || !origin.allFinite() || !(max_range > 0.0)) return none;
  const Eigen::Vector3d d = direction / len;
  // Start where the ray enters the tree's bounding box (castRay needs a start inside the key
  // range, and skipping the empty space above the terrain saves most of the steps).
  double t0 = 0.0;
  double t1 = max_range;
  for (int a = 0; a < 3; ++a) {
    if (d[a] == 0.0) {
      if (origin[a] < impl_->bb_min[a] || origin[a] > impl_->bb_max[a]) return none;
      continue;
    }
    double ta = (impl_->bb_min[a] - origin[a]) / d[a];
    double tb = (impl_->bb_max[a] - origin[a]) / d[a];
    if (ta > tb) std::swap(ta, tb);
    t0 = std::max(t0, ta);
    t1 = std::min(t1, tb);
  }
  if (t0 > t1) return none;
  // Skip the blocks whose highest voxel top lies below the ray over the whole block.
  const Impl& m = *impl_;
  const double bs = Impl::kBlock * m.tree.getResolution();
  double t_start = -1.0;
  detail::dda(
      origin.head<2>(), d.head<2>(), m.block_origin, bs, m.block_cols, m.block_rows, t0, t1,
      [&](int i, int j, double ta, double tb) {
        const double zlow = std::min(origin.z() + d.z() * ta, origin.z() + d.z() * tb);
        if (zlow >
            m.block_top[static_cast<std::size_t>(j) * static_cast<std::size_t>(m.block_cols) +
                        static_cast<std::size_t>(i)]) {
          return false;
        }
        t_start = ta;
        return true;
      });
  if (t_start < 0.0) return none;
  t0 = t_start;
  const double res = m.tree.getResolution();
  const Eigen::Vector3d start = origin + t0 * d;
  octomap::point3d end;
  const bool hit =
      m.tree.castRay(octomap::point3d(static_cast<float>(start.x()), static_cast<float>(start.y()),
                                      static_cast<float>(start.z())),
                     octomap::point3d(static_cast<float>(d.x()), static_cast<float>(d.y()),
                                      static_cast<float>(d.z())),
                     end, true, (t1 - t0) + res);
  if (!hit) return none;
  // Entry of the ray into the hit voxel (slab test on its box).
  const Eigen::Vector3d c(end.x(), end.y(), end.z());
  double ta = 0.0;
  double tb = std::numeric_limits<double>::infinity();
  for (int a = 0; a < 3; ++a) {
    if (d[a] == 0.0) continue;
    double u = (c[a] - 0.5 * res - origin[a]) / d[a];
    double v = (c[a] + 0.5 * res - origin[a]) / d[a];
    if (u > v) std::swap(u, v);
    ta = std::max(ta, u);
    tb = std::min(tb, v);
  }
  double t = ta <= tb ? ta : (c - origin).dot(d);
  t = std::max(t, t0);
  if (t > max_range) return none;
  return RayHit{origin + t * d, t, true};
}

std::optional<double> OctreeTerrain::top_height(double x, double y) const {
  const octomap::OcTree& tree = impl_->tree;
  octomap::OcTreeKey key;
  if (!tree.coordToKeyChecked(octomap::point3d(static_cast<float>(x), static_cast<float>(y), 0.0F),
                              key)) {
    return std::nullopt;
  }
  const int top = tree.coordToKey(impl_->bb_max.z() - 0.5 * tree.getResolution());
  const int bot = tree.coordToKey(impl_->bb_min.z() + 0.5 * tree.getResolution());
  for (int kz = top; kz >= bot; --kz) {
    key[2] = static_cast<octomap::key_type>(kz);
    const octomap::OcTreeNode* n = tree.search(key);
    if (n != nullptr && tree.isNodeOccupied(n)) {
      return tree.keyToCoord(key[2]) + 0.5 * tree.getResolution();
    }
  }
  return std::nullopt;
}

bool OctreeTerrain::occupied(const Eigen::Vector3d& p) const {
  const octomap::OcTreeNode* n = impl_->tree.search(p.x(), p.y(), p.z());
  return n != nullptr && impl_->tree.isNodeOccupied(n);
}

double OctreeTerrain::resolution() const {
  return impl_->tree.getResolution();
}
std::size_t OctreeTerrain::leaf_count() const {
  return impl_->tree.getNumLeafNodes();
}
std::size_t OctreeTerrain::memory_bytes() const {
  return impl_->tree.memoryUsage();
}

}  // namespace msh::terrain
