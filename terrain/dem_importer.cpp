#include "terrain/dem_importer.hpp"

#include <cpl_error.h>
#include <gdal_priv.h>
#include <ogr_spatialref.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <memory>
#include <mutex>
#include <sstream>
#include <vector>

namespace msh::terrain {
namespace {

// Elevations beyond +-100 km are not terrain on any body we fly over (Mars spans about
// -8.2 km to +21.9 km, Smith et al. 2001, JGR 106(E10), 23689): treat them as nodata.
constexpr double kMaxAbsElevation = 1e5;  // [m]
constexpr std::int64_t kMaxSourcePixels = 1LL << 30;
constexpr double kMinResolution = 1e-3;  // [m]
// Relief (max - min) above which a DEM is implausible as one site's terrain: Mars' deepest
// local relief is Valles Marineris' ~7 km below its plateau (Smith et al. 2001); tens of km
// means wrong units (feet, cm) or an unmasked fill value.
constexpr double kMaxPlausibleRelief = 10e3;  // [m]
// A resampled cell is known when at least this share of its interpolation weight came from
// valid pixels (1 up to rounding: any real weight on a nodata pixel makes it unknown).
constexpr double kKnownWeight = 1.0 - 1e-6;
// Without a CRS, a geotransform inside the lon/lat box with pixels this small is probably in
// degrees, not metres (1e-2 deg is ~600 m on Mars, ~1.1 km on Earth; no DEM has cm pixels
// that far from the origin's km).
constexpr double kDegreeLikePixel = 1e-2;

void gdal_init() {
  static std::once_flag once;
  std::call_once(once, [] { GDALAllRegister(); });
}

std::string last_gdal_error() {
  const char* msg = CPLGetLastErrorMsg();
  return (msg != nullptr && *msg != '\0') ? std::string(msg) : std::string("no details from GDAL");
}

struct DatasetCloser {
  void operator()(GDALDataset* ds) const { GDALClose(GDALDataset::ToHandle(ds)); }
};

// Fills invalid cells from the mean of their valid 8-neighbours, front by front (deterministic:
// each front reads only values valid before it). Returns the number of filled cells.
std::int64_t fill_nodata(std::vector<double>& z, std::vector<std::uint8_t>& valid, int w, int h) {
  auto idx = [w](int x, int y) {
    return static_cast<std::size_t>(y) * static_cast<std::size_t>(w) + static_cast<std::size_t>(x);
  };
  std::vector<std::size_t> front;
  for (int y = 0; y < h; ++y) {
    for (int x = 0; x < w; ++x) {
      if (valid[idx(x, y)]) continue;
      bool near = false;
      for (int dy = -1; dy <= 1 && !near; ++dy) {
        for (int dx = -1; dx <= 1 && !near; ++dx) {
          const int nx = x + dx;
          const int ny = y + dy;
          near = nx >= 0 && ny >= 0 && nx < w && ny < h && valid[idx(nx, ny)];
        }
      }
      if (near) front.push_back(idx(x, y));
    }
  }
  std::int64_t filled = 0;
  std::vector<double> values;
  std::vector<std::uint8_t> queued(valid.size(), 0);
  while (!front.empty()) {
    values.assign(front.size(), 0.0);
    for (std::size_t k = 0; k < front.size(); ++k) {
      const int x = static_cast<int>(front[k] % static_cast<std::size_t>(w));
      const int y = static_cast<int>(front[k] / static_cast<std::size_t>(w));
      double sum = 0.0;
      int n = 0;
      for (int dy = -1; dy <= 1; ++dy) {
        for (int dx = -1; dx <= 1; ++dx) {
          const int nx = x + dx;
          const int ny = y + dy;
          if (nx >= 0 && ny >= 0 && nx < w && ny < h && valid[idx(nx, ny)]) {
            sum += z[idx(nx, ny)];
            ++n;
          }
        }
      }
      values[k] = sum / n;
    }
    std::vector<std::size_t> next;
    for (std::size_t k = 0; k < front.size(); ++k) {
      z[front[k]] = values[k];
      valid[front[k]] = 1;
      ++filled;
    }
    for (std::size_t i : front) {
      const int x = static_cast<int>(i % static_cast<std::size_t>(w));
      const int y = static_cast<int>(i / static_cast<std::size_t>(w));
      for (int dy = -1; dy <= 1; ++dy) {
        for (int dx = -1; dx <= 1; ++dx) {
          const int nx = x + dx;
          const int ny = y + dy;
          if (nx < 0 || ny < 0 || nx >= w || ny >= h) continue;
          const std::size_t j = idx(nx, ny);
          if (!valid[j] && !queued[j]) {
            queued[j] = 1;
            next.push_back(j);
          }
        }
      }
    }
    std::sort(next.begin(), next.end());
    front = std::move(next);
  }
  return filled;
}

// k x k box average (k odd or even, centred) through a summed-area table, clamped at borders.
std::vector<double> box_filter(const std::vector<double>& z, int w, int h, int k) {
  std::vector<double> sat(static_cast<std::size_t>(w + 1) * static_cast<std::size_t>(h + 1), 0.0);
  auto s = [&](int x, int y) -> double& {
    return sat[static_cast<std::size_t>(y) * static_cast<std::size_t>(w + 1) +
               static_cast<std::size_t>(x)];
  };
  for (int y = 0; y < h; ++y) {
    for (int x = 0; x < w; ++x) {
      s(x + 1, y + 1) = z[static_cast<std::size_t>(y) * static_cast<std::size_t>(w) +
                          static_cast<std::size_t>(x)] +
                        s(x, y + 1) + s(x + 1, y) - s(x, y);
    }
  }
  std::vector<double> out(z.size());
  const int lo = (k - 1) / 2;
  const int hi = k / 2;
  for (int y = 0; y < h; ++y) {
    const int y0 = std::max(0, y - lo);
    const int y1 = std::min(h, y + hi + 1);
    for (int x = 0; x < w; ++x) {
      const int x0 = std::max(0, x - lo);
      const int x1 = std::min(w, x + hi + 1);
      const double sum = s(x1, y1) - s(x0, y1) - s(x1, y0) + s(x0, y0);
      out[static_cast<std::size_t>(y) * static_cast<std::size_t>(w) + static_cast<std::size_t>(x)] =
          sum / ((x1 - x0) * (y1 - y0));
    }
  }
  return out;
}

double bilinear(const std::vector<double>& z, int w, int h, double px, double py) {
  px = std::clamp(px, 0.0, w - 1.0);
  py = std::clamp(py, 0.0, h - 1.0);
  const int x0 = std::min(static_cast<int>(px), w - 2);
  const int y0 = std::min(static_cast<int>(py), h - 2);
  const double tx = px - x0;
  const double ty = py - y0;
  auto at = [&](int x, int y) {
    return z[static_cast<std::size_t>(y) * static_cast<std::size_t>(w) +
             static_cast<std::size_t>(x)];
  };
  return (at(x0, y0) * (1.0 - tx) + at(x0 + 1, y0) * tx) * (1.0 - ty) +
         (at(x0, y0 + 1) * (1.0 - tx) + at(x0 + 1, y0 + 1) * tx) * ty;
}

DemError dem_error(const std::string& name, const std::string& what) {
  return DemError(name + ": " + what);
}

using Dataset = std::unique_ptr<GDALDataset, DatasetCloser>;

void check_options(const DemImportOptions& opt, const std::string& name) {
  if (!std::isfinite(opt.resolution) || opt.resolution < 0.0 ||
      (opt.resolution > 0.0 && opt.resolution < kMinResolution)) {
    throw dem_error(name, "absurd resolution " + std::to_string(opt.resolution) +
                              " m (use 0 for native, or >= 1 mm)");
  }
  if (opt.crop && (!opt.roi_min.allFinite() || !opt.roi_max.allFinite() ||
                   !(opt.roi_min.array() < opt.roi_max.array()).all())) {
    throw dem_error(name, "crop region must have finite min < max");
  }
}

Dataset open_raster(const std::string& name) {
  Dataset ds(GDALDataset::FromHandle(
      GDALOpenEx(name.c_str(), GDAL_OF_RASTER | GDAL_OF_READONLY, nullptr, nullptr, nullptr)));
  if (!ds) {
    const char* msg = CPLGetLastErrorMsg();
    throw dem_error(
        name,
        std::string("unsupported or unreadable raster format (") +
            ((msg != nullptr && *msg != '\0') ? msg : "no GDAL raster driver recognises the file") +
            ")");
  }
  return ds;
}

/// The raster's size and north-up geotransform gt, checked; into info.
void read_geometry(GDALDataset& ds, const std::string& name, DemInfo* info, double gt[6]) {
  info->driver = ds.GetDriver() != nullptr ? ds.GetDriver()->GetDescription() : "unknown";
  const int w = ds.GetRasterXSize();
  const int h = ds.GetRasterYSize();
  info->source_cols = w;
  info->source_rows = h;
  if (ds.GetRasterCount() < 1) throw dem_error(name, "no raster band");
  if (w < 2 || h < 2)
    throw dem_error(
        name, "raster is " + std::to_string(w) + "x" + std::to_string(h) + ", need at least 2x2");
  if (static_cast<std::int64_t>(w) * h > kMaxSourcePixels) {
    throw dem_error(name, "raster is " + std::to_string(w) + "x" + std::to_string(h) +
                              " pixels, more than the 2^30 supported");
  }
  if (ds.GetGeoTransform(gt) != CE_None)
    throw dem_error(name, "no georeferencing (geotransform) in the file");
  if (gt[2] != 0.0 || gt[4] != 0.0)
    throw dem_error(name, "rotated/sheared geotransform is not supported");
  if (!std::isfinite(gt[0]) || !std::isfinite(gt[3]) || !std::isfinite(gt[1]) ||
      !std::isfinite(gt[5]) || gt[1] == 0.0 || gt[5] == 0.0) {
    throw dem_error(name, "invalid geotransform (zero or non-finite pixel size)");
  }
  info->source_pixel_size = Eigen::Vector2d(std::abs(gt[1]), std::abs(gt[5]));
}

/// Band 1 as metres (scale and offset applied), nodata filled from valid neighbours; `known`
/// gets 1 for each pixel the source measured, 0 for nodata.
std::vector<double> read_elevations(GDALDataset& ds, const std::string& name, int w, int h,
                                    DemInfo* info, std::vector<std::uint8_t>* known) {
  GDALRasterBand* band = ds.GetRasterBand(1);
  std::vector<double> z(static_cast<std::size_t>(w) * static_cast<std::size_t>(h));
  CPLErrorReset();
  if (band->RasterIO(GF_Read, 0, 0, w, h, z.data(), w, h, GDT_Float64, 0, 0, nullptr) != CE_None) {
    throw dem_error(name, "cannot read the raster (" + last_gdal_error() + ")");
  }
  int has_nodata = 0;
  const double nodata = band->GetNoDataValue(&has_nodata);
  info->has_nodata = has_nodata != 0;
  info->nodata_value = nodata;
  int has_scale = 0;
  int has_offset = 0;
  double scale = band->GetScale(&has_scale);
  double offset = band->GetOffset(&has_offset);
  if (!has_scale || !std::isfinite(scale) || scale == 0.0) scale = 1.0;
  if (!has_offset || !std::isfinite(offset)) offset = 0.0;
  std::vector<std::uint8_t> valid(z.size(), 1);
  std::int64_t n_valid = 0;
  double zmin = std::numeric_limits<double>::infinity();
  double zmax = -std::numeric_limits<double>::infinity();
  for (std::size_t i = 0; i < z.size(); ++i) {
    const double v = z[i];
    bool ok = std::isfinite(v);
    if (ok && info->has_nodata && (v == nodata || std::abs(v - nodata) <= 1e-6 * std::abs(nodata)))
      ok = false;
    const double m = v * scale + offset;
    if (ok && !(std::abs(m) <= kMaxAbsElevation)) ok = false;
    valid[i] = ok ? 1 : 0;
    z[i] = ok ? m : 0.0;
    n_valid += ok ? 1 : 0;
    if (ok) {
      zmin = std::min(zmin, m);
      zmax = std::max(zmax, m);
    }
  }
  if (n_valid == 0) throw dem_error(name, "every cell is nodata");
  info->source_elevation = Eigen::Vector2d(zmin, zmax);
  *known = valid;
  info->nodata_filled = fill_nodata(z, valid, w, h);
  info->nodata_fraction = static_cast<double>(info->nodata_filled) / static_cast<double>(z.size());
  return z;
}

/// The local metric frame: how its points map to the source CRS, and the DEM's extent in it.
struct LocalFrame {
  double xc = 0.0;  // DEM centre in the source CRS
  double yc = 0.0;
  std::unique_ptr<OGRSpatialReference> geo;
  std::unique_ptr<OGRSpatialReference> local;
  std::unique_ptr<OGRCoordinateTransformation> to_geo;  // set for a geographic CRS
  std::unique_ptr<OGRCoordinateTransformation> to_local;
  double unit = 1.0;  // metres per CRS unit (projected)
  Eigen::Vector2d ext_min;
  Eigen::Vector2d ext_max;
  double native_res = 0.0;
};

/// info's CRS name, body radius and geographic flag; the metres per unit of a projected CRS.
void describe_crs(const OGRSpatialReference* srs, DemInfo* info, double* unit) {
  if (srs == nullptr || srs->IsEmpty()) {
    info->crs = "none (coordinates assumed in metres)";
    return;
  }
  info->has_crs = true;
  const char* n = srs->GetName();
  info->crs = n != nullptr ? n : "unnamed";
  const char* auth = srs->GetAuthorityName(nullptr);
  const char* code = srs->GetAuthorityCode(nullptr);
  if (auth != nullptr && code != nullptr) info->crs += std::string(" (") + auth + ":" + code + ")";
  OGRErr err = OGRERR_NONE;
  info->body_radius = srs->GetSemiMajor(&err);
  if (err != OGRERR_NONE) info->body_radius = 0.0;
  info->geographic = srs->IsGeographic() != 0;
  if (!info->geographic) {
    *unit = srs->GetLinearUnits(static_cast<const char**>(nullptr));
    if (!(*unit > 0.0) || !std::isfinite(*unit)) *unit = 1.0;
  }
}

/// Azimuthal equidistant about the DEM centre on the file's own datum: the transforms, the
/// inner rectangle of the pixel-centre box (sampled along its edges) and the native pixel size
/// in metres at the centre.
void geographic_frame(const OGRSpatialReference& srs, const double gt[6], int w, int h,
                      const std::string& name, const DemInfo& info, LocalFrame* f) {
  const double xc = f->xc;
  const double yc = f->yc;
  f->geo = std::make_unique<OGRSpatialReference>(srs);
  f->geo->SetAxisMappingStrategy(OAMS_TRADITIONAL_GIS_ORDER);
  f->local = std::make_unique<OGRSpatialReference>();
  if (f->local->CopyGeogCSFrom(f->geo.get()) != OGRERR_NONE ||
      f->local->SetAE(yc, xc, 0.0, 0.0) != OGRERR_NONE) {
    throw dem_error(name, "cannot set up a local frame for CRS '" + info.crs + "'");
  }
  f->local->SetAxisMappingStrategy(OAMS_TRADITIONAL_GIS_ORDER);
  f->to_geo.reset(OGRCreateCoordinateTransformation(f->local.get(), f->geo.get()));
  f->to_local.reset(OGRCreateCoordinateTransformation(f->geo.get(), f->local.get()));
  if (!f->to_geo || !f->to_local)
    throw dem_error(name, "cannot transform CRS '" + info.crs + "' (" + last_gdal_error() + ")");
  const double lon_a = gt[0] + 0.5 * gt[1];
  const double lon_b = gt[0] + (w - 0.5) * gt[1];
  const double lat_a = gt[3] + 0.5 * gt[5];
  const double lat_b = gt[3] + (h - 0.5) * gt[5];
  const double west = std::min(lon_a, lon_b);
  const double east = std::max(lon_a, lon_b);
  const double south = std::min(lat_a, lat_b);
  const double north = std::max(lat_a, lat_b);
  if (south < -90.0 || north > 90.0) throw dem_error(name, "latitudes outside [-90, 90]");
  constexpr int kEdge = 33;
  std::vector<double> ex;
  std::vector<double> ey;
  for (int k = 0; k < kEdge; ++k) {
    const double t = static_cast<double>(k) / (kEdge - 1);
    ex.insert(ex.end(), {west, east, west + t * (east - west), west + t * (east - west)});
    ey.insert(ey.end(), {south + t * (north - south), south + t * (north - south), south, north});
  }
  if (!f->to_local->Transform(static_cast<int>(ex.size()), ex.data(), ey.data())) {
    throw dem_error(name, "cannot project the DEM corners to the local frame");
  }
  f->ext_min = Eigen::Vector2d(-1e300, -1e300);
  f->ext_max = Eigen::Vector2d(1e300, 1e300);
  for (std::size_t k = 0; k < ex.size(); k += 4) {
    f->ext_min.x() = std::max(f->ext_min.x(), ex[k]);
    f->ext_max.x() = std::min(f->ext_max.x(), ex[k + 1]);
    f->ext_min.y() = std::max(f->ext_min.y(), ey[k + 2]);
    f->ext_max.y() = std::min(f->ext_max.y(), ey[k + 3]);
  }
  double px[3] = {xc, xc + std::abs(gt[1]), xc};
  double py[3] = {yc, yc, yc + std::abs(gt[5])};
  if (!f->to_local->Transform(3, px, py)) throw dem_error(name, "cannot project the DEM centre");
  f->native_res =
      std::min(std::hypot(px[1] - px[0], py[1] - py[0]), std::hypot(px[2] - px[0], py[2] - py[0]));
}

/// The CRS (into info) and the local metric frame of the DEM, cropped as the options ask.
LocalFrame local_frame(GDALDataset& ds, const double gt[6], int w, int h,
                       const DemImportOptions& opt, const std::string& name, DemInfo* info) {
  const OGRSpatialReference* srs = ds.GetSpatialRef();
  LocalFrame f;
  f.xc = gt[0] + gt[1] * w / 2.0;
  f.yc = gt[3] + gt[5] * h / 2.0;
  info->center_crs = Eigen::Vector2d(f.xc, f.yc);
  describe_crs(srs, info, &f.unit);
  if (info->geographic) {
    geographic_frame(*srs, gt, w, h, name, *info, &f);
  } else {
    const double hx = (w - 1) / 2.0 * std::abs(gt[1]) * f.unit;
    const double hy = (h - 1) / 2.0 * std::abs(gt[5]) * f.unit;
    f.ext_min = Eigen::Vector2d(-hx, -hy);
    f.ext_max = Eigen::Vector2d(hx, hy);
    f.native_res = std::min(std::abs(gt[1]), std::abs(gt[5])) * f.unit;
  }
  if (!(f.ext_max.array() > f.ext_min.array()).all() || !f.ext_min.allFinite() ||
      !f.ext_max.allFinite()) {
    throw dem_error(name, "DEM has no usable extent");
  }
  if (opt.crop) {
    f.ext_min = f.ext_min.cwiseMax(opt.roi_min);
    f.ext_max = f.ext_max.cwiseMin(opt.roi_max);
    if (!(f.ext_max.array() > f.ext_min.array()).all())
      throw dem_error(name, "crop region does not overlap the DEM");
  }
  return f;
}

/// The output grid over the frame's extent at resolution res.
struct OutputGrid {
  int cols = 0;
  int rows = 0;
  Eigen::Vector2d origin = Eigen::Vector2d::Zero();
};

OutputGrid output_grid(const LocalFrame& f, double res, const DemImportOptions& opt,
                       const std::string& name) {
  const Eigen::Vector2d& ext_min = f.ext_min;
  const Eigen::Vector2d& ext_max = f.ext_max;
  const double ncols = std::floor((ext_max.x() - ext_min.x()) / res + 1e-9) + 1.0;
  const double nrows = std::floor((ext_max.y() - ext_min.y()) / res + 1e-9) + 1.0;
  if (ncols < 2.0 || nrows < 2.0) {
    std::ostringstream s;
    s << "resolution " << res << " m is coarser than the DEM extent (" << ext_max.x() - ext_min.x()
      << " x " << ext_max.y() - ext_min.y() << " m)";
    throw dem_error(name, s.str());
  }
  if (ncols * nrows > static_cast<double>(opt.max_cells)) {
    std::ostringstream s;
    s << "resolution " << res << " m would give " << ncols << " x " << nrows << " cells (limit "
      << opt.max_cells << ")";
    throw dem_error(name, s.str());
  }
  OutputGrid g;
  g.cols = static_cast<int>(ncols);
  g.rows = static_cast<int>(nrows);
  g.origin =
      Eigen::Vector2d(ext_min.x() + 0.5 * ((ext_max.x() - ext_min.x()) - (g.cols - 1) * res),
                      ext_min.y() + 0.5 * ((ext_max.y() - ext_min.y()) - (g.rows - 1) * res));
  return g;
}

/// The output grid's heights and known mask: the source (and its 0/1 validity) box-prefiltered
/// when downsampling by 2x or more (odd width, so the box stays centred on its pixel), then
/// sampled bilinearly. A cell is known when all its weight came from valid pixels.
struct Resampled {
  std::vector<float> heights;
  std::vector<std::uint8_t> known;
  std::int64_t unknown = 0;
};

Resampled resample(const std::vector<double>& z, const std::vector<std::uint8_t>& valid, int w,
                   int h, const double gt[6], const LocalFrame& f, const OutputGrid& g, double res,
                   const std::string& name) {
  const int cols = g.cols;
  const int rows = g.rows;
  const int fk = static_cast<int>(std::floor(res / f.native_res + 1e-9));
  const int k = fk >= 2 ? 2 * (fk / 2) + 1 : 1;
  const std::vector<double> src = k >= 2 ? box_filter(z, w, h, k) : z;
  std::vector<double> weight(valid.begin(), valid.end());
  if (k >= 2) weight = box_filter(weight, w, h, k);
  Resampled out;
  const std::size_t n = static_cast<std::size_t>(cols) * static_cast<std::size_t>(rows);
  out.heights.resize(n);
  out.known.resize(n);
  std::vector<double> bx(static_cast<std::size_t>(cols));
  std::vector<double> by(static_cast<std::size_t>(cols));
  for (int r = 0; r < rows; ++r) {
    const double y = g.origin.y() + r * res;
    for (int c = 0; c < cols; ++c) {
      bx[static_cast<std::size_t>(c)] = g.origin.x() + c * res;
      by[static_cast<std::size_t>(c)] = y;
    }
    if (f.to_geo) {
      if (!f.to_geo->Transform(cols, bx.data(), by.data()))
        throw dem_error(name, "cannot map the local grid to the DEM's CRS");
    } else {
      for (int c = 0; c < cols; ++c) {
        bx[static_cast<std::size_t>(c)] = f.xc + bx[static_cast<std::size_t>(c)] / f.unit;
        by[static_cast<std::size_t>(c)] = f.yc + by[static_cast<std::size_t>(c)] / f.unit;
      }
    }
    for (int c = 0; c < cols; ++c) {
      const double px = (bx[static_cast<std::size_t>(c)] - gt[0]) / gt[1] - 0.5;
      const double py = (by[static_cast<std::size_t>(c)] - gt[3]) / gt[5] - 0.5;
      const std::size_t i = static_cast<std::size_t>(r) * static_cast<std::size_t>(cols) +
                            static_cast<std::size_t>(c);
      out.heights[i] = static_cast<float>(bilinear(src, w, h, px, py));
      const bool known = bilinear(weight, w, h, px, py) >= kKnownWeight;
      out.known[i] = known ? 1 : 0;
      out.unknown += known ? 0 : 1;
    }
  }
  return out;
}

std::string percent(double fraction) {
  std::ostringstream s;
  s.precision(1);
  s << std::fixed << 100.0 * fraction << " %";
  return s.str();
}

/// The source's extent in its CRS and in metres, and what of it the heightmap leaves out.
void describe_extent(const double gt[6], int w, int h, const LocalFrame& f, const OutputGrid& g,
                     double res, DemInfo* info) {
  const double e0 = gt[0];
  const double e1 = gt[0] + w * gt[1];
  const double n0 = gt[3];
  const double n1 = gt[3] + h * gt[5];
  info->source_min_crs = Eigen::Vector2d(std::min(e0, e1), std::min(n0, n1));
  info->source_max_crs = Eigen::Vector2d(std::max(e0, e1), std::max(n0, n1));
  // Pixel-centre box plus one pixel: exact for a projected CRS, at the centre for lon/lat.
  const Eigen::Vector2d pixel_m =
      info->geographic ? Eigen::Vector2d(f.native_res, f.native_res)
                       : Eigen::Vector2d(std::abs(gt[1]) * f.unit, std::abs(gt[5]) * f.unit);
  if (info->geographic) {
    info->source_size_m = f.ext_max - f.ext_min + pixel_m;
  } else {
    info->source_size_m = Eigen::Vector2d(w * pixel_m.x(), h * pixel_m.y());
  }
  if (!info->cropped) {
    const Eigen::Vector2d grid_m((g.cols - 1) * res, (g.rows - 1) * res);
    info->border_m = 0.5 * (info->source_size_m - grid_m);
  }
}

/// Warnings on lossy or implausible input, into info.
void warn(const double gt[6], DemInfo* info) {
  const DemInfo& in = *info;
  if (in.nodata_filled > 0) {
    info->warnings.push_back(
        percent(in.nodata_fraction) + " of the source pixels are nodata (" +
        std::to_string(in.nodata_filled) + " of " +
        std::to_string(static_cast<std::int64_t>(in.source_cols) * in.source_rows) + "); " +
        percent(in.unknown_fraction) +
        " of the heightmap cells are unknown ground: unsafe for landing, their heights a fill "
        "from the neighbours for the physics only");
  }
  const double relief = in.source_elevation.y() - in.source_elevation.x();
  if (relief > kMaxPlausibleRelief) {
    std::ostringstream s;
    s.precision(1);
    s << std::fixed << "elevation relief " << relief / 1e3 << " km (" << in.source_elevation.x()
      << " .. " << in.source_elevation.y() << " m) is implausible for one site (more than "
      << kMaxPlausibleRelief / 1e3 << " km): wrong units or an unmasked fill value?";
    info->warnings.push_back(s.str());
  }
  if (!in.has_crs) {
    const bool degree_like = std::abs(gt[1]) < kDegreeLikePixel &&
                             std::abs(gt[5]) < kDegreeLikePixel &&
                             in.source_min_crs.x() >= -360.0 && in.source_max_crs.x() <= 360.0 &&
                             in.source_min_crs.y() >= -90.0 && in.source_max_crs.y() <= 90.0;
    std::ostringstream s;
    s << "no CRS in the file: coordinates taken as projected metres";
    if (degree_like) {
      s << ", but the pixel size (" << std::abs(gt[1]) << " x " << std::abs(gt[5])
        << ") and origin look like longitude/latitude degrees: the map would be "
           "~1e5 times too small; give the file its CRS (gdal_edit.py -a_srs)";
    }
    info->warnings.push_back(s.str());
  }
}

}  // namespace

std::vector<std::string> describe_source(const DemInfo& info) {
  std::vector<std::string> lines;
  std::ostringstream s;
  s.precision(10);
  s << info.source_cols << " x " << info.source_rows << " px of " << info.source_pixel_size.x()
    << " x " << info.source_pixel_size.y() << (info.geographic ? " deg" : " CRS units")
    << ", extent " << info.source_min_crs.x() << " .. " << info.source_max_crs.x() << " x "
    << info.source_min_crs.y() << " .. " << info.source_max_crs.y();
  s.precision(1);
  s << std::fixed << (info.geographic ? " (~" : " (") << info.source_size_m.x() << " x "
    << info.source_size_m.y() << " m)";
  lines.push_back(s.str());
  s.str("");
  s.precision(3);
  s << "elevation " << info.source_elevation.x() << " .. " << info.source_elevation.y()
    << " m (relief " << info.source_elevation.y() - info.source_elevation.x() << " m), nodata "
    << info.nodata_filled << " px (" << percent(info.nodata_fraction) << ")";
  lines.push_back(s.str());
  if (!info.cropped && (info.border_m.array() > 1e-6).any()) {
    s.str("");
    s.precision(2);
    s << "the heightmap leaves " << info.border_m.x() << " m on the west and east and "
      << info.border_m.y()
      << " m on the south and north of the source's extent out: its outermost cells sit on the "
         "outermost pixel centres (no height is measured beyond them)";
    lines.push_back(s.str());
  }
  return lines;
}

DemImporter::DemImporter(DemImportOptions options) : options_(std::move(options)) {}

Terrain DemImporter::import(const std::filesystem::path& path, DemInfo* info_out) const {
  const std::string name = path.string();
  const DemImportOptions& opt = options_;
  check_options(opt, name);
  std::error_code ec;
  if (!std::filesystem::exists(path, ec)) throw dem_error(name, "file not found");
  if (!std::filesystem::is_regular_file(path, ec)) throw dem_error(name, "not a regular file");

  gdal_init();
  CPLErrorHandlerPusher quiet(CPLQuietErrorHandler);
  CPLErrorReset();
  const Dataset ds = open_raster(name);
  DemInfo info;
  info.path = name;
  double gt[6] = {0, 1, 0, 0, 0, 1};
  read_geometry(*ds, name, &info, gt);
  const int w = info.source_cols;
  const int h = info.source_rows;
  info.cropped = opt.crop;
  // Read band 1 as double, apply scale/offset, and mark nodata.
  std::vector<std::uint8_t> valid;
  const std::vector<double> z = read_elevations(*ds, name, w, h, &info, &valid);
  // CRS and the map from the local metric frame to source pixel coordinates.
  const LocalFrame frame = local_frame(*ds, gt, w, h, opt, name, &info);
  const double res = opt.resolution > 0.0 ? opt.resolution : frame.native_res;
  if (!(res > 0.0) || !std::isfinite(res)) throw dem_error(name, "cannot determine a resolution");
  const OutputGrid grid = output_grid(frame, res, opt, name);
  Resampled rs = resample(z, valid, w, h, gt, frame, grid, res, name);
  info.unknown_cells = rs.unknown;
  info.unknown_fraction = static_cast<double>(rs.unknown) / static_cast<double>(rs.known.size());
  describe_extent(gt, w, h, frame, grid, res, &info);
  warn(gt, &info);

  Terrain t;
  t.heightmap = Heightmap(grid.cols, grid.rows, res, grid.origin, std::move(rs.heights));
  if (rs.unknown > 0) t.known = std::move(rs.known);
  t.crs = info.crs;
  t.source = name;
  if (info_out) *info_out = info;
  return t;
}

}  // namespace msh::terrain
