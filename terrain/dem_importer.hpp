#pragma once
#include <cstdint>
#include <filesystem>
#include <stdexcept>
#include <string>
#include <vector>
#include "config/input_error.hpp"

#include <Eigen/Core>

#include "terrain/terrain.hpp"

namespace msh::terrain {

/// A DEM that cannot be imported; what() names the file and the problem.
struct DemError : public msh::config::InputError {
  using msh::config::InputError::InputError;
};

/// How to import a DEM.
struct DemImportOptions {
  /// Output cell size [m]; 0 keeps the source's pixel size (converted to metres).
  double resolution = 0.0;
  /// Crop to [roi_min, roi_max] in the local metric frame (metres from the DEM centre, ENU).
  bool crop = false;
  Eigen::Vector2d roi_min = Eigen::Vector2d::Zero();
  Eigen::Vector2d roi_max = Eigen::Vector2d::Zero();
  /// Largest output grid accepted (cells); larger requests are an error, not a silent clamp.
  std::int64_t max_cells = 8192LL * 8192LL;
};

/// What the import found out about the source.
struct DemInfo {
  std::string path;
  std::string driver;       // GDAL driver short name (GTiff, PDS, AAIGrid, ...)
  std::string crs;          // CRS name ("none" if the file has none)
  bool has_crs = false;     // the file names a CRS
  bool geographic = false;  // lat/lon source, converted to a local azimuthal-equidistant frame
  int source_cols = 0;
  int source_rows = 0;
  Eigen::Vector2d source_pixel_size = Eigen::Vector2d::Zero();  // [CRS units], positive
  Eigen::Vector2d center_crs =
      Eigen::Vector2d::Zero();  // DEM centre in the source CRS (E,N or lon,lat)
  // The source's own extent: its pixels' outer edges, in the source CRS (E,N or lon,lat).
  Eigen::Vector2d source_min_crs = Eigen::Vector2d::Zero();
  Eigen::Vector2d source_max_crs = Eigen::Vector2d::Zero();
  // The same extent in metres (exact for a projected CRS; at the centre for a geographic one).
  Eigen::Vector2d source_size_m = Eigen::Vector2d::Zero();
  // Elevation range of the source's valid pixels, scale and offset applied [m].
  Eigen::Vector2d source_elevation = Eigen::Vector2d::Zero();
  double body_radius = 0.0;  // semi-major axis of the source datum [m] (0 if unknown)
  bool has_nodata = false;
  double nodata_value = 0.0;
  std::int64_t nodata_filled = 0;  // source pixels without data, filled from their neighbours
  double nodata_fraction = 0.0;    // nodata_filled / source pixels [-]
  // Heightmap cells resampled from any nodata pixel: unknown ground (Terrain::known = 0).
  std::int64_t unknown_cells = 0;
  double unknown_fraction = 0.0;  // unknown_cells / heightmap cells [-]
  // How much of the source's extent lies outside the heightmap on each side (x: west and east
  // each, y: south and north each) [m]: the grid's outermost cells sit on the outermost pixel
  // centres (a bilinear surface has no value beyond them), so half a pixel per side, plus what
  // a resolution that does not divide the extent leaves over (split evenly). 0 when cropped.
  Eigen::Vector2d border_m = Eigen::Vector2d::Zero();
  bool cropped = false;
  // Implausible or lossy input, one sentence each (nodata share, relief, missing CRS); the
  // import goes on, the caller prints them.
  std::vector<std::string> warnings;
};

/// The source as the import found it, one line each: its own size, pixel and extent (CRS units
/// and metres), its elevation range and nodata share, and what of its extent the heightmap
/// leaves out and why. For `msh terrain` and the scenario load's log.
std::vector<std::string> describe_source(const DemInfo& info);

/// Imports DEMs through GDAL (GeoTIFF, PDS3 .IMG as HiRISE DTMs ship, PDS4, ISIS3, ESRI ASCII
/// grid, anything else GDAL reads as a north-up raster) into a heightmap in a local metric
/// ENU frame centred on the DEM centre: projected CRSs are shifted (and scaled to metres);
/// geographic CRSs are mapped through an azimuthal equidistant projection about the centre on
/// the file's own datum (distances from the centre are exact geodesics). Nodata (the band's
/// nodata value, NaN/inf, or |z| > 1e5 m) is unknown ground: the Terrain's `known` mask marks
/// every cell resampled from a nodata pixel (any weight in its bilinear / box support), and the
/// height there is a fill from valid neighbours for the physics only, never read as 0.
/// The grid is resampled bilinearly (box-prefiltered when downsampling) and optionally cropped.
class DemImporter {
 public:
  explicit DemImporter(DemImportOptions options = {});

  /// Reads the file. Throws DemError (naming the file) for a missing file, an unsupported
  /// format, a raster without georeferencing or rotated, an all-nodata raster, an absurd
  /// resolution or size, or an empty crop.
  [[nodiscard]] Terrain import(const std::filesystem::path& path, DemInfo* info = nullptr) const;

 private:
  DemImportOptions options_;
};

}  // namespace msh::terrain
