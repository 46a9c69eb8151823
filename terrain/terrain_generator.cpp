#include "terrain/terrain_generator.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <stdexcept>
#include <string>
#include <vector>

#include "engine/rng.hpp"

namespace msh::terrain {
namespace {

constexpr double kDegToRad = std::numbers::pi / 180.0;
constexpr std::int64_t kMaxCells = 8192LL * 8192LL;  // 256 MiB of float heights

// Sub-stream salts: craters and rocks draw from their own streams so that changing one
// model's parameters does not move the other's features.
constexpr std::uint64_t kNoiseSalt = 0x6e6f697365ULL;
constexpr std::uint64_t kCraterSalt = 0x637261746572ULL;
constexpr std::uint64_t kRockSalt = 0x726f636bULL;

// Value noise lattice: a hash of (seed, octave, ix, iy) mapped to [-1, 1].
double lattice(std::uint64_t seed, std::int64_t ix, std::int64_t iy) {
  std::uint64_t h =
      engine::splitmix64_mix(seed ^ static_cast<std::uint64_t>(ix) * 0x9e3779b97f4a7c15ULL);
  h = engine::splitmix64_mix(h ^ static_cast<std::uint64_t>(iy) * 0xc2b2ae3d27d4eb4fULL);
  return static_cast<double>(h >> 11U) * (2.0 / 9007199254740992.0) - 1.0;
}

// Quintic fade 6t^5 - 15t^4 + 10t^3 (Perlin 2002, "Improving noise"), C2 across cells.
double fade(double t) {
  return t * t * t * (t * (t * 6.0 - 15.0) + 10.0);
}

// Lattice values of one octave over the map, computed once (the same numbers lattice() gives).
struct LatticeTable {
  std::uint64_t seed = 0;
  std::int64_t ix0 = 0;
  std::int64_t iy0 = 0;
  std::int64_t nx = 0;
  std::int64_t ny = 0;
  std::vector<double> v;

  double at(std::int64_t ix, std::int64_t iy) const {
    const std::int64_t i = ix - ix0;
    const std::int64_t j = iy - iy0;
    if (i < 0 || j < 0 || i >= nx || j >= ny) return lattice(seed, ix, iy);
    return v[static_cast<std::size_t>(j * nx + i)];
  }
};

LatticeTable lattice_table(std::uint64_t seed, double x0, double x1, double y0, double y1,
                           std::int64_t limit) {
  LatticeTable t;
  t.seed = seed;
  t.ix0 = static_cast<std::int64_t>(std::floor(x0)) - 1;
  t.iy0 = static_cast<std::int64_t>(std::floor(y0)) - 1;
  t.nx = static_cast<std::int64_t>(std::floor(x1)) + 3 - t.ix0;
  t.ny = static_cast<std::int64_t>(std::floor(y1)) + 3 - t.iy0;
  if (t.nx * t.ny > limit) {
    t.nx = 0;  // too fine to be worth a table: lattice() on demand
    t.ny = 0;
    return t;
  }
  t.v.resize(static_cast<std::size_t>(t.nx * t.ny));
  for (std::int64_t j = 0; j < t.ny; ++j) {
    for (std::int64_t i = 0; i < t.nx; ++i) {
      t.v[static_cast<std::size_t>(j * t.nx + i)] = lattice(seed, t.ix0 + i, t.iy0 + j);
    }
  }
  return t;
}

double value_noise(const LatticeTable& table, double x, double y) {
  const double fx = std::floor(x);
  const double fy = std::floor(y);
  const auto ix = static_cast<std::int64_t>(fx);
  const auto iy = static_cast<std::int64_t>(fy);
  const double tx = fade(x - fx);
  const double ty = fade(y - fy);
  const double v00 = table.at(ix, iy);
  const double v10 = table.at(ix + 1, iy);
  const double v01 = table.at(ix, iy + 1);
  const double v11 = table.at(ix + 1, iy + 1);
  return (v00 * (1.0 - tx) + v10 * tx) * (1.0 - ty) + (v01 * (1.0 - tx) + v11 * tx) * ty;
}

// Poisson draw: counts unit-rate exponential arrivals up to the mean (exact); for large means
// a rounded normal approximation (error < 1e-3 in distribution for mean > 1e5).
std::int64_t poisson(engine::Rng& rng, double mean) {
  if (mean <= 0.0) return 0;
  if (mean > 1e5) {
    return std::max<std::int64_t>(0, std::llround(rng.normal(mean, std::sqrt(mean))));
  }
  std::int64_t n = 0;
  double t = rng.exponential(1.0);
  while (t <= mean) {
    ++n;
    t += rng.exponential(1.0);
  }
  return n;
}

void require(bool ok, const std::string& what) {
  if (!ok) throw std::invalid_argument("terrain generator: " + what);
}

double rock_q(double k) {
  return 1.79 + 0.152 / k;
}

// Rock number density per m^2 per m of diameter: n(D) = -dF/dD / (pi D^2 / 4).
double rock_number_density(double k, double d) {
  const double q = rock_q(k);
  return k * q * std::exp(-q * d) / (std::numbers::pi * d * d / 4.0);
}

// Cumulative number of rocks per m^2 with diameter in [dmin, D], tabulated on a geometric
// grid (trapezoid rule on log D), for sampling diameters by inversion.
struct RockTable {
  std::vector<double> d;
  std::vector<double> cum;
};

RockTable rock_table(const GeneratorParams& p) {
  constexpr int kN = 2048;
  RockTable t;
  t.d.resize(kN);
  t.cum.resize(kN);
  const double ratio = std::log(p.rock_max_diameter / p.rock_min_diameter);
  for (int i = 0; i < kN; ++i) {
    t.d[i] = p.rock_min_diameter * std::exp(ratio * i / (kN - 1));
  }
  t.cum[0] = 0.0;
  for (int i = 1; i < kN; ++i) {
    // dN = n(D) dD = n(D) D dlnD.
    const double f0 = rock_number_density(p.rock_abundance, t.d[i - 1]) * t.d[i - 1];
    const double f1 = rock_number_density(p.rock_abundance, t.d[i]) * t.d[i];
    t.cum[i] = t.cum[i - 1] + 0.5 * (f0 + f1) * (std::log(t.d[i]) - std::log(t.d[i - 1]));
  }
  return t;
}

double sample_rock_diameter(const RockTable& t, double u) {
  const double target = u * t.cum.back();
  const auto it = std::upper_bound(t.cum.begin(), t.cum.end(), target);
  const auto i = static_cast<std::size_t>(std::clamp<std::ptrdiff_t>(
      it - t.cum.begin(), 1, static_cast<std::ptrdiff_t>(t.cum.size() - 1)));
  const double span = t.cum[i] - t.cum[i - 1];
  const double a = span > 0.0 ? (target - t.cum[i - 1]) / span : 0.0;
  return t.d[i - 1] + a * (t.d[i] - t.d[i - 1]);
}

// Crater elevation change at distance r from the centre: paraboloid bowl from floor (h - d) to
// the rim crest (h) inside, ejecta falling as (r/R)^-3 outside, blended to 0 at the extent.
double crater_profile(const Crater& c, double extent, double r) {
  const double rr = c.diameter / 2.0;
  const double s = r / rr;
  if (s <= 1.0) return c.rim_height - c.depth + c.depth * s * s;
  if (s >= extent) return 0.0;
  const double tail = 1.0 / (extent * extent * extent);
  return c.rim_height * (1.0 / (s * s * s) - tail) / (1.0 - tail);
}

// The generated grid: cols x rows posts from origin (the south-west post) at res.
struct Grid {
  int cols = 0;
  int rows = 0;
  Eigen::Vector2d origin = Eigen::Vector2d::Zero();
  double res = 0.0;

  std::size_t index(int c, int r) const {
    return static_cast<std::size_t>(r) * static_cast<std::size_t>(cols) +
           static_cast<std::size_t>(c);
  }
  Eigen::Vector2d post(int c, int r) const { return origin + Eigen::Vector2d(c, r) * res; }
  // The posts' extent.
  double x_hi() const { return origin.x() + (cols - 1) * res; }
  double y_hi() const { return origin.y() + (rows - 1) * res; }
};

// One fBm octave: its lattice seed, frequency, amplitude and offset in lattice units.
struct Octave {
  std::uint64_t seed;
  double inv_wavelength;
  double amplitude;
  Eigen::Vector2d offset;
};

std::vector<Octave> fbm_octaves(const GeneratorParams& p, engine::Rng& noise_rng) {
  std::vector<Octave> octaves;
  double amp = p.fbm_amplitude;
  double wl = p.fbm_wavelength;
  for (int i = 0; i < p.fbm_octaves; ++i) {
    Octave o{noise_rng.next_u64(), 1.0 / wl, amp, Eigen::Vector2d::Zero()};
    // One draw per statement (DESIGN.md), y first: the order GCC used to pick for the arguments.
    const double oy = noise_rng.uniform(0.0, 1024.0);
    const double ox = noise_rng.uniform(0.0, 1024.0);
    o.offset = Eigen::Vector2d(ox, oy);
    octaves.push_back(o);
    amp *= p.fbm_roughness;
    wl *= 0.5;
  }
  return octaves;
}

// Base heights: fBm + regional plane + dunes.
std::vector<double> base_heights(const GeneratorParams& p, const Grid& g, std::uint64_t seed) {
  engine::Rng noise_rng(engine::splitmix64_mix(seed ^ kNoiseSalt));
  const std::vector<Octave> octaves = fbm_octaves(p, noise_rng);
  std::vector<LatticeTable> tables;
  tables.reserve(octaves.size());
  const Eigen::Vector2d& origin = g.origin;
  const Eigen::Vector2d far = origin + Eigen::Vector2d(g.cols - 1, g.rows - 1) * g.res;
  for (const Octave& o : octaves) {
    tables.push_back(lattice_table(
        o.seed, origin.x() * o.inv_wavelength + o.offset.x(),
        far.x() * o.inv_wavelength + o.offset.x(), origin.y() * o.inv_wavelength + o.offset.y(),
        far.y() * o.inv_wavelength + o.offset.y(), static_cast<std::int64_t>(g.cols) * g.rows));
  }
  const double slope = std::tan(p.slope_deg * kDegToRad);
  // Downhill direction (clockwise from north) in ENU.
  const Eigen::Vector2d downhill(std::sin(p.slope_azimuth_deg * kDegToRad),
                                 std::cos(p.slope_azimuth_deg * kDegToRad));
  const Eigen::Vector2d dune_dir(std::sin(p.dune_azimuth_deg * kDegToRad),
                                 std::cos(p.dune_azimuth_deg * kDegToRad));
  const double dune_k = 2.0 * std::numbers::pi / p.dune_wavelength;
  std::vector<double> z(static_cast<std::size_t>(g.cols) * static_cast<std::size_t>(g.rows), 0.0);
  for (int r = 0; r < g.rows; ++r) {
    for (int c = 0; c < g.cols; ++c) {
      const Eigen::Vector2d xy = g.post(c, r);
      const Eigen::Vector2d local = xy - p.center;
      double h = p.base_elevation - slope * downhill.dot(local);
      for (std::size_t k = 0; k < octaves.size(); ++k) {
        const Octave& o = octaves[k];
        h += o.amplitude * value_noise(tables[k], xy.x() * o.inv_wavelength + o.offset.x(),
                                       xy.y() * o.inv_wavelength + o.offset.y());
      }
      if (p.dune_amplitude > 0.0) h += p.dune_amplitude * std::sin(dune_k * dune_dir.dot(local));
      z[g.index(c, r)] = h;
    }
  }
  return z;
}

// Craters: Poisson count (of the given mean), uniform centres, truncated power-law diameters by
// inversion.
std::vector<Crater> draw_craters(const GeneratorParams& p, const Grid& g, std::uint64_t seed,
                                 double mean) {
  engine::Rng crater_rng(engine::splitmix64_mix(seed ^ kCraterSalt));
  const std::int64_t n_craters = poisson(crater_rng, mean);
  const double tmin = std::pow(p.crater_min_diameter / p.crater_max_diameter, p.crater_sfd_slope);
  std::vector<Crater> craters;
  for (std::int64_t i = 0; i < n_craters; ++i) {
    Crater cr;
    const double cy = crater_rng.uniform(g.origin.y(), g.y_hi());  // y first, as the offsets
    const double cx = crater_rng.uniform(g.origin.x(), g.x_hi());
    cr.center = Eigen::Vector2d(cx, cy);
    const double u = crater_rng.uniform();
    // N(>=D)/N(>=Dmin) = (D/Dmin)^-b, truncated at Dmax: D = Dmin (1 - u (1 - tmin))^(-1/b).
    cr.diameter =
        p.crater_min_diameter * std::pow(1.0 - u * (1.0 - tmin), -1.0 / p.crater_sfd_slope);
    const double fresh = 1.0 - p.crater_degradation * crater_rng.uniform();
    cr.depth = fresh * p.crater_depth_ratio * cr.diameter;
    cr.rim_height = fresh * p.crater_rim_ratio * cr.diameter;
    craters.push_back(cr);
  }
  return craters;
}

// The posts within reach of centre: columns [*c0, *c1], rows [*r0, *r1].
void posts_within(const Grid& g, const Eigen::Vector2d& centre, double reach, int* c0, int* c1,
                  int* r0, int* r1) {
  const Eigen::Vector2d& origin = g.origin;
  *c0 = std::max(0, static_cast<int>(std::floor((centre.x() - reach - origin.x()) / g.res)));
  *c1 =
      std::min(g.cols - 1, static_cast<int>(std::ceil((centre.x() + reach - origin.x()) / g.res)));
  *r0 = std::max(0, static_cast<int>(std::floor((centre.y() - reach - origin.y()) / g.res)));
  *r1 =
      std::min(g.rows - 1, static_cast<int>(std::ceil((centre.y() + reach - origin.y()) / g.res)));
}

void add_craters(const GeneratorParams& p, const Grid& g, const std::vector<Crater>& craters,
                 std::vector<double>* z) {
  for (const Crater& cr : craters) {
    int c0 = 0;
    int c1 = 0;
    int r0 = 0;
    int r1 = 0;
    posts_within(g, cr.center, 0.5 * cr.diameter * p.crater_ejecta_extent, &c0, &c1, &r0, &r1);
    for (int r = r0; r <= r1; ++r) {
      for (int c = c0; c <= c1; ++c) {
        const Eigen::Vector2d d = g.post(c, r) - cr.center;
        (*z)[g.index(c, r)] += crater_profile(cr, p.crater_ejecta_extent, d.norm());
      }
    }
  }
}

// Rocks: Poisson count, uniform positions, Golombek-Rapp diameters, standing on the ground.
std::vector<Rock> draw_rocks(const GeneratorParams& p, const Grid& g, std::uint64_t seed,
                             const Heightmap& ground) {
  engine::Rng rock_rng(engine::splitmix64_mix(seed ^ kRockSalt));
  const RockTable table = rock_table(p);
  const std::int64_t n_rocks = poisson(rock_rng, table.cum.back() * p.size_x * p.size_y);
  std::vector<Rock> rocks;
  rocks.reserve(static_cast<std::size_t>(n_rocks));
  for (std::int64_t i = 0; i < n_rocks; ++i) {
    Rock rk;
    const double ky = rock_rng.uniform(g.origin.y(), g.y_hi());  // y first, as the offsets
    const double kx = rock_rng.uniform(g.origin.x(), g.x_hi());
    rk.center = Eigen::Vector2d(kx, ky);
    rk.diameter = sample_rock_diameter(table, rock_rng.uniform());
    rk.height = p.rock_height_ratio * rk.diameter;
    rk.base_z = ground.height_at(rk.center.x(), rk.center.y());
    rocks.push_back(rk);
  }
  return rocks;
}

// Each rock a half-ellipsoid z = H sqrt(1 - (r / a)^2), a = D / 2, over the heights; the cell
// nearest the centre always gets the rock top so that rocks smaller than a cell still show.
void add_rocks(const Grid& g, const std::vector<Rock>& rocks, std::vector<float>* heights) {
  std::vector<float>& hs = *heights;
  for (const Rock& rk : rocks) {
    const double a = 0.5 * rk.diameter;
    int c0 = 0;
    int c1 = 0;
    int r0 = 0;
    int r1 = 0;
    posts_within(g, rk.center, a, &c0, &c1, &r0, &r1);
    for (int r = r0; r <= r1; ++r) {
      for (int c = c0; c <= c1; ++c) {
        const double dist = (g.post(c, r) - rk.center).norm();
        if (dist >= a) continue;
        const double s = dist / a;
        const double top = rk.base_z + rk.height * std::sqrt(1.0 - s * s);
        hs[g.index(c, r)] = std::max(hs[g.index(c, r)], static_cast<float>(top));
      }
    }
    const int cn = std::clamp(static_cast<int>(std::lround((rk.center.x() - g.origin.x()) / g.res)),
                              0, g.cols - 1);
    const int rn = std::clamp(static_cast<int>(std::lround((rk.center.y() - g.origin.y()) / g.res)),
                              0, g.rows - 1);
    float& cell = hs[g.index(cn, rn)];
    cell = std::max(cell, static_cast<float>(rk.base_z + rk.height));
  }
}

}  // namespace

double rock_cumulative_area(double k, double d) {
  return k * std::exp(-rock_q(k) * d);
}

TerrainGenerator::TerrainGenerator(const GeneratorParams& params) : params_(params) {
  const GeneratorParams& p = params_;
  require(std::isfinite(p.resolution) && p.resolution >= 0.01 && p.resolution <= 100.0,
          "resolution must be in [0.01, 100] m, got " + std::to_string(p.resolution));
  require(std::isfinite(p.size_x) && std::isfinite(p.size_y) && p.size_x >= 2.0 * p.resolution &&
              p.size_y >= 2.0 * p.resolution,
          "size must be finite and at least two cells");
  const double cells = (p.size_x / p.resolution + 1.0) * (p.size_y / p.resolution + 1.0);
  require(cells <= static_cast<double>(kMaxCells),
          "size/resolution give " + std::to_string(cells) + " cells (limit 8192 x 8192)");
  require(p.center.allFinite() && std::isfinite(p.base_elevation),
          "center/base_elevation not finite");
  require(p.fbm_amplitude >= 0.0 && p.fbm_wavelength > 0.0 && p.fbm_octaves >= 0 &&
              p.fbm_octaves <= 24 && p.fbm_roughness > 0.0 && p.fbm_roughness < 1.0,
          "fbm: amplitude >= 0, wavelength > 0, octaves in [0, 24], roughness in (0, 1)");
  require(p.slope_deg >= 0.0 && p.slope_deg < 80.0, "slope_deg must be in [0, 80)");
  require(p.dune_amplitude >= 0.0 && p.dune_wavelength > 0.0,
          "dune amplitude >= 0, wavelength > 0");
  require(p.crater_density >= 0.0 && std::isfinite(p.crater_density),
          "crater_density must be >= 0");
  require(p.crater_sfd_slope > 0.0 && p.crater_sfd_slope < 10.0,
          "crater_sfd_slope must be in (0, 10)");
  require(p.crater_min_diameter > 0.0 && p.crater_max_diameter >= p.crater_min_diameter,
          "crater diameters: 0 < min <= max");
  require(p.crater_depth_ratio >= 0.0 && p.crater_depth_ratio <= 1.0 && p.crater_rim_ratio >= 0.0 &&
              p.crater_rim_ratio <= 1.0,
          "crater depth/rim ratios must be in [0, 1]");
  require(p.crater_degradation >= 0.0 && p.crater_degradation <= 1.0,
          "crater_degradation must be in [0, 1]");
  require(p.crater_ejecta_extent >= 1.0 && p.crater_ejecta_extent <= 20.0,
          "crater_ejecta_extent must be in [1, 20] radii");
  require(p.rock_abundance >= 0.0 && p.rock_abundance <= 0.5,
          "rock_abundance k must be in [0, 0.5]");
  require(p.rock_min_diameter > 0.0 && p.rock_max_diameter >= p.rock_min_diameter,
          "rock diameters: 0 < min <= max");
  require(p.rock_height_ratio >= 0.0 && p.rock_height_ratio <= 2.0,
          "rock_height_ratio must be in [0, 2]");
  require(expected_rock_count() <= 2e7,
          "rock model gives more than 2e7 rocks: raise rock_min_diameter");
  require(expected_crater_count() <= 1e6, "crater model gives more than 1e6 craters");
}

double TerrainGenerator::expected_crater_count() const {
  const GeneratorParams& p = params_;
  const double area_km2 = p.size_x * p.size_y * 1e-6;
  const double frac =
      1.0 - std::pow(p.crater_min_diameter / p.crater_max_diameter, p.crater_sfd_slope);
  return p.crater_density * area_km2 * frac;
}

double TerrainGenerator::expected_rock_count() const {
  const GeneratorParams& p = params_;
  if (p.rock_abundance <= 0.0) return 0.0;
  return rock_table(p).cum.back() * p.size_x * p.size_y;
}

Terrain TerrainGenerator::generate(std::uint64_t seed) const {
  const GeneratorParams& p = params_;
  Grid g;
  g.cols = static_cast<int>(std::llround(p.size_x / p.resolution)) + 1;
  g.rows = static_cast<int>(std::llround(p.size_y / p.resolution)) + 1;
  g.origin =
      p.center - 0.5 * Eigen::Vector2d((g.cols - 1) * p.resolution, (g.rows - 1) * p.resolution);
  g.res = p.resolution;

  // 1. Base: fBm + regional plane + dunes.
  std::vector<double> z = base_heights(p, g, seed);

  Terrain out;
  out.crs = "local ENU (generated)";
  out.source = "generated(seed=" + std::to_string(seed) + ")";

  // 2. Craters.
  out.craters = draw_craters(p, g, seed, expected_crater_count());
  add_craters(p, g, out.craters, &z);

  std::vector<float> heights(z.size());
  std::transform(z.begin(), z.end(), heights.begin(),
                 [](double v) { return static_cast<float>(v); });
  const Heightmap ground(g.cols, g.rows, p.resolution, g.origin, heights);

  // 3. Rocks, standing on the cratered surface.
  if (p.rock_abundance > 0.0) {
    out.rocks = draw_rocks(p, g, seed, ground);
    add_rocks(g, out.rocks, &heights);
  }
  out.heightmap = Heightmap(g.cols, g.rows, p.resolution, g.origin, std::move(heights));
  return out;
}

}  // namespace msh::terrain
