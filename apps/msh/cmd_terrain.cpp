// `msh terrain`: import a DEM or generate Mars terrain, print its stats, write .bt and PNGs.
#include <spdlog/spdlog.h>
#include <CLI/CLI.hpp>

#include <cstdio>
#include <filesystem>
#include <memory>
#include <stdexcept>
#include <string>
#include <vector>

#include "msh/commands.hpp"
#include "terrain/dem_importer.hpp"
#include "terrain/hazard_map.hpp"
#include "terrain/octree_terrain.hpp"
#include "terrain/terrain_generator.hpp"
#include "terrain/terrain_images.hpp"

namespace msh::app {
namespace {

struct TerrainOptions {
  std::string dem;
  bool generate = false;
  std::uint64_t seed = 1;
  double size = 256.0;
  double resolution = 0.0;
  std::vector<double> crop;
  std::string out;
  std::string cache;
  double voxel = 0.0;
  bool no_octree = false;
  terrain::HazardLimits limits;
};

/// Generates or imports the terrain; `extra` gets a line on the import ("" when generated).
terrain::Terrain load_terrain(const TerrainOptions& o, std::string* extra) {
  try {
    if (o.generate) {
      terrain::GeneratorParams p;
      p.size_x = o.size;
      p.size_y = o.size;
      p.resolution = o.resolution > 0.0 ? o.resolution : 0.25;
      return terrain::TerrainGenerator(p).generate(o.seed);
    }
    terrain::DemImportOptions io;
    io.resolution = o.resolution;
    if (!o.crop.empty()) {
      if (o.crop.size() != 4)
        throw BadInput("msh terrain: --crop takes xmin,ymin,xmax,ymax (metres)");
      io.crop = true;
      io.roi_min = Eigen::Vector2d(o.crop[0], o.crop[1]);
      io.roi_max = Eigen::Vector2d(o.crop[2], o.crop[3]);
    }
    terrain::DemInfo info;
    terrain::Terrain t = terrain::DemImporter(io).import(o.dem, &info);
    *extra = "driver " + info.driver;
    for (const std::string& line : terrain::describe_source(info))
      *extra += "\n            " + line;
    if (info.unknown_cells > 0) {
      *extra += "\n            unknown " + std::to_string(info.unknown_cells) +
                " heightmap cells (nodata: unsafe, heights filled for the physics only)";
    }
    for (const std::string& w : info.warnings)
      spdlog::warn("{}: {}", o.dem, w);
    return t;
  } catch (const terrain::DemError& e) {
    throw BadInput(e.what());
  } catch (const std::invalid_argument& e) {
    throw BadInput(std::string("msh terrain: ") + e.what());
  }
}

void print_terrain(const terrain::Terrain& t, const std::string& extra, bool generated) {
  const terrain::Heightmap& hm = t.heightmap;
  const Eigen::Vector2d ext = hm.max_xy() - hm.min_xy();
  const Eigen::Vector2d zr = hm.height_range();
  std::printf("source      %s\n", t.source.c_str());
  std::printf("crs         %s\n", t.crs.c_str());
  if (!extra.empty()) std::printf("import      %s\n", extra.c_str());
  std::printf("size        %d x %d cells\n", hm.cols(), hm.rows());
  std::printf("resolution  %.4f m\n", hm.resolution());
  std::printf("extent      %.2f m x %.2f m (x %.2f .. %.2f, y %.2f .. %.2f)\n", ext.x(), ext.y(),
              hm.min_xy().x(), hm.max_xy().x(), hm.min_xy().y(), hm.max_xy().y());
  std::printf("elevation   %.3f .. %.3f m (relief %.3f m)\n", zr.x(), zr.y(), zr.y() - zr.x());
  if (generated)
    std::printf("features    %zu craters, %zu rocks\n", t.craters.size(), t.rocks.size());
}

/// Writes terrain.bt (unless --no-octree) and the PNGs into `dir`.
void write_terrain_files(const TerrainOptions& o, const terrain::Heightmap& hm,
                         const terrain::HazardMap& hazard, const std::filesystem::path& dir) {
  if (!o.no_octree) {
    const terrain::OctreeParams op{o.voxel > 0.0 ? o.voxel : hm.resolution(), 1};
    bool cached = false;
    std::unique_ptr<terrain::OctreeTerrain> tree;
    try {
      tree = o.cache.empty() ? terrain::OctreeTerrain::build(hm, op)
                             : terrain::OctreeTerrain::load_or_build(hm, op, o.cache, &cached);
    } catch (const std::invalid_argument& e) {
      throw BadInput(std::string("msh terrain: ") + e.what());
    }
    tree->write_bt(dir / "terrain.bt");
    std::printf("octree      %.3f m voxels, %zu leaves, %.1f MB%s -> %s\n", tree->resolution(),
                tree->leaf_count(), static_cast<double>(tree->memory_bytes()) / 1e6,
                cached ? " (from cache)" : "", (dir / "terrain.bt").string().c_str());
  }
  terrain::write_png(terrain::hillshade(hm), dir / "hillshade.png");
  terrain::write_png(terrain::slope_image(hm), dir / "slope.png");
  terrain::write_png(terrain::hazard_image(hazard), dir / "hazard.png");
  std::printf("images      %s, %s, %s\n", (dir / "hillshade.png").string().c_str(),
              (dir / "slope.png").string().c_str(), (dir / "hazard.png").string().c_str());
}

int run_terrain(const TerrainOptions& o) {
  if (o.dem.empty() == !o.generate)
    throw BadInput("msh terrain: give exactly one of --dem FILE or --generate");
  std::string extra;
  const terrain::Terrain t = load_terrain(o, &extra);
  print_terrain(t, extra, o.generate);

  terrain::HazardMap hazard = [&] {
    try {
      return terrain::HazardMap(t, o.limits);
    } catch (const std::invalid_argument& e) {
      throw BadInput(std::string("msh terrain: ") + e.what());
    }
  }();
  std::printf(
      "safe        %.1f %% of cells (slope <= %.1f deg, roughness <= %.2f m, rocks <= %.2f m, "
      "footprint r %.2f m)\n",
      100.0 * hazard.safe_fraction(), o.limits.max_slope_deg, o.limits.max_roughness,
      o.limits.clearance, o.limits.footprint_radius);

  if (o.out.empty()) return kExitOk;
  const std::filesystem::path dir(o.out);
  std::error_code ec;
  std::filesystem::create_directories(dir, ec);
  if (ec)
    throw BadInput("msh terrain: cannot create --out directory " + o.out + ": " + ec.message());
  write_terrain_files(o, t.heightmap, hazard, dir);
  return kExitOk;
}

std::function<int()> setup(CLI::App& sub) {
  auto o = std::make_shared<TerrainOptions>();
  sub.add_option("--dem", o->dem,
                 "DEM to import (GeoTIFF, PDS .IMG, PDS4, ISIS3, ESRI ASCII grid, ...)");
  sub.add_flag("--generate", o->generate, "generate procedural Mars terrain instead");
  sub.add_option("--seed", o->seed, "seed of the generated terrain");
  sub.add_option("--size", o->size, "side of the generated square [m]");
  sub.add_option("--resolution", o->resolution,
                 "cell size [m] (DEM: resample, 0 = native; generate: default 0.25)");
  sub.add_option("--crop", o->crop, "DEM crop xmin,ymin,xmax,ymax [m, from the DEM centre]")
      ->delimiter(',');
  sub.add_option("--out", o->out, "directory for terrain.bt, hillshade.png, slope.png, hazard.png");
  sub.add_option("--cache", o->cache,
                 "OctoMap cache directory (reuse a .bt built from the same DEM)");
  sub.add_option("--voxel", o->voxel, "OctoMap voxel size [m] (default: the cell size)");
  sub.add_flag("--no-octree", o->no_octree, "skip the OctoMap build");
  sub.add_option("--max-slope", o->limits.max_slope_deg, "hazard map: max slope [deg]");
  sub.add_option("--max-roughness", o->limits.max_roughness, "hazard map: max roughness [m]");
  sub.add_option("--clearance", o->limits.clearance, "hazard map: rock clearance [m]");
  sub.add_option("--footprint", o->limits.footprint_radius, "hazard map: footprint radius [m]");
  return [o] { return run_terrain(*o); };
}

const CommandRegistrar reg{
    {"terrain", "import or generate terrain, print its stats, write .bt and PNGs", setup}};

}  // namespace
}  // namespace msh::app
