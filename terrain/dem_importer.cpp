#include "terrain/dem_importer.hpp"

#include <cpl_error.h>
#include <gdal_priv.h>
#include <ogr_spatialref.h>

#include <algorithm>
#include <cmath>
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

}  // namespace

DemImporter::DemImporter(DemImportOptions options) : options_(std::move(options)) {}

Terrain DemImporter::import(const std::filesystem::path& path, DemInfo* info_out) const {
  const std::string name = path.string();
  auto fail = [&](const std::string& what) -> DemError { return DemError(name + ": " + what); };
  const DemImportOptions& opt = options_;
  if (!std::isfinite(opt.resolution) || opt.resolution < 0.0 ||
      (opt.resolution > 0.0 && opt.resolution < kMinResolution)) {
    throw fail("absurd resolution " + std::to_string(opt.resolution) +
               " m (use 0 for native, or >= 1 mm)");
  }
  if (opt.crop && (!opt.roi_min.allFinite() || !opt.roi_max.allFinite() ||
                   !(opt.roi_min.array() < opt.roi_max.array()).all())) {
    throw fail("crop region must have finite min < max");
  }
  std::error_code ec;
  if (!std::filesystem::exists(path, ec)) throw fail("file not found");
  if (!std::filesystem::is_regular_file(path, ec)) throw fail("not a regular file");

  gdal_init();
  CPLErrorHandlerPusher quiet(CPLQuietErrorHandler);
  CPLErrorReset();
  std::unique_ptr<GDALDataset, DatasetCloser> ds(GDALDataset::FromHandle(
      GDALOpenEx(name.c_str(), GDAL_OF_RASTER | GDAL_OF_READONLY, nullptr, nullptr, nullptr)));
  if (!ds) {
    const char* msg = CPLGetLastErrorMsg();
    throw fail(
        std::string("unsupported or unreadable raster format (") +
        ((msg != nullptr && *msg != '\0') ? msg : "no GDAL raster driver recognises the file") +
        ")");
  }
  DemInfo info;
  info.path = name;
  info.driver = ds->GetDriver() != nullptr ? ds->GetDriver()->GetDescription() : "unknown";
  const int w = ds->GetRasterXSize();
  const int h = ds->GetRasterYSize();
  info.source_cols = w;
  info.source_rows = h;
  if (ds->GetRasterCount() < 1) throw fail("no raster band");
  if (w < 2 || h < 2)
    throw fail("raster is " + std::to_string(w) + "x" + std::to_string(h) + ", need at least 2x2");
  if (static_cast<std::int64_t>(w) * h > kMaxSourcePixels) {
    throw fail("raster is " + std::to_string(w) + "x" + std::to_string(h) +
               " pixels, more than the 2^30 supported");
  }
  double gt[6] = {0, 1, 0, 0, 0, 1};
  if (ds->GetGeoTransform(gt) != CE_None)
    throw fail("no georeferencing (geotransform) in the file");
  if (gt[2] != 0.0 || gt[4] != 0.0) throw fail("rotated/sheared geotransform is not supported");
  if (!std::isfinite(gt[0]) || !std::isfinite(gt[3]) || !std::isfinite(gt[1]) ||
      !std::isfinite(gt[5]) || gt[1] == 0.0 || gt[5] == 0.0) {
    throw fail("invalid geotransform (zero or non-finite pixel size)");
  }
  info.source_pixel_size = Eigen::Vector2d(std::abs(gt[1]), std::abs(gt[5]));

  // Read band 1 as double, apply scale/offset, and mark nodata.
  GDALRasterBand* band = ds->GetRasterBand(1);
  std::vector<double> z(static_cast<std::size_t>(w) * static_cast<std::size_t>(h));
  CPLErrorReset();
  if (band->RasterIO(GF_Read, 0, 0, w, h, z.data(), w, h, GDT_Float64, 0, 0, nullptr) != CE_None) {
    throw fail("cannot read the raster (" + last_gdal_error() + ")");
  }
  int has_nodata = 0;
  const double nodata = band->GetNoDataValue(&has_nodata);
  info.has_nodata = has_nodata != 0;
  info.nodata_value = nodata;
  int has_scale = 0;
  int has_offset = 0;
  double scale = band->GetScale(&has_scale);
  double offset = band->GetOffset(&has_offset);
  if (!has_scale || !std::isfinite(scale) || scale == 0.0) scale = 1.0;
  if (!has_offset || !std::isfinite(offset)) offset = 0.0;
  std::vector<std::uint8_t> valid(z.size(), 1);
  std::int64_t n_valid = 0;
  for (std::size_t i = 0; i < z.size(); ++i) {
    const double v = z[i];
    bool ok = std::isfinite(v);
    if (ok && info.has_nodata && (v == nodata || std::abs(v - nodata) <= 1e-6 * std::abs(nodata)))
      ok = false;
    const double m = v * scale + offset;
    if (ok && !(std::abs(m) <= kMaxAbsElevation)) ok = false;
    valid[i] = ok ? 1 : 0;
    z[i] = ok ? m : 0.0;
    n_valid += ok ? 1 : 0;
  }
  if (n_valid == 0) throw fail("every cell is nodata");
  info.nodata_filled = fill_nodata(z, valid, w, h);

  // CRS and the map from the local metric frame to source pixel coordinates.
  const OGRSpatialReference* srs = ds->GetSpatialRef();
  const double xc = gt[0] + gt[1] * w / 2.0;
  const double yc = gt[3] + gt[5] * h / 2.0;
  info.center_crs = Eigen::Vector2d(xc, yc);
  std::unique_ptr<OGRSpatialReference> geo;
  std::unique_ptr<OGRSpatialReference> local;
  std::unique_ptr<OGRCoordinateTransformation> to_geo;
  std::unique_ptr<OGRCoordinateTransformation> to_local;
  double unit = 1.0;  // metres per CRS unit (projected)
  Eigen::Vector2d ext_min;
  Eigen::Vector2d ext_max;
  double native_res = 0.0;
  if (srs == nullptr || srs->IsEmpty()) {
    info.crs = "none (coordinates assumed in metres)";
  } else {
    const char* n = srs->GetName();
    info.crs = n != nullptr ? n : "unnamed";
    const char* auth = srs->GetAuthorityName(nullptr);
    const char* code = srs->GetAuthorityCode(nullptr);
    if (auth != nullptr && code != nullptr) info.crs += std::string(" (") + auth + ":" + code + ")";
    OGRErr err = OGRERR_NONE;
    info.body_radius = srs->GetSemiMajor(&err);
    if (err != OGRERR_NONE) info.body_radius = 0.0;
    info.geographic = srs->IsGeographic() != 0;
    if (!info.geographic) {
      unit = srs->GetLinearUnits(static_cast<const char**>(nullptr));
      if (!(unit > 0.0) || !std::isfinite(unit)) unit = 1.0;
    }
  }
  if (info.geographic) {
    // Azimuthal equidistant about the DEM centre on the file's own datum.
    geo = std::make_unique<OGRSpatialReference>(*srs);
    geo->SetAxisMappingStrategy(OAMS_TRADITIONAL_GIS_ORDER);
    local = std::make_unique<OGRSpatialReference>();
    if (local->CopyGeogCSFrom(geo.get()) != OGRERR_NONE ||
        local->SetAE(yc, xc, 0.0, 0.0) != OGRERR_NONE) {
      throw fail("cannot set up a local frame for CRS '" + info.crs + "'");
    }
    local->SetAxisMappingStrategy(OAMS_TRADITIONAL_GIS_ORDER);
    to_geo.reset(OGRCreateCoordinateTransformation(local.get(), geo.get()));
    to_local.reset(OGRCreateCoordinateTransformation(geo.get(), local.get()));
    if (!to_geo || !to_local)
      throw fail("cannot transform CRS '" + info.crs + "' (" + last_gdal_error() + ")");
    // Inner rectangle of the pixel-centre box, sampled along its edges.
    const double lon_a = gt[0] + 0.5 * gt[1];
    const double lon_b = gt[0] + (w - 0.5) * gt[1];
    const double lat_a = gt[3] + 0.5 * gt[5];
    const double lat_b = gt[3] + (h - 0.5) * gt[5];
    const double west = std::min(lon_a, lon_b);
    const double east = std::max(lon_a, lon_b);
    const double south = std::min(lat_a, lat_b);
    const double north = std::max(lat_a, lat_b);
    if (south < -90.0 || north > 90.0) throw fail("latitudes outside [-90, 90]");
    constexpr int kEdge = 33;
    std::vector<double> ex;
    std::vector<double> ey;
    for (int k = 0; k < kEdge; ++k) {
      const double f = static_cast<double>(k) / (kEdge - 1);
      ex.insert(ex.end(), {west, east, west + f * (east - west), west + f * (east - west)});
      ey.insert(ey.end(), {south + f * (north - south), south + f * (north - south), south, north});
    }
    if (!to_local->Transform(static_cast<int>(ex.size()), ex.data(), ey.data())) {
      throw fail("cannot project the DEM corners to the local frame");
    }
    ext_min = Eigen::Vector2d(-1e300, -1e300);
    ext_max = Eigen::Vector2d(1e300, 1e300);
    for (std::size_t k = 0; k < ex.size(); k += 4) {
      ext_min.x() = std::max(ext_min.x(), ex[k]);
      ext_max.x() = std::min(ext_max.x(), ex[k + 1]);
      ext_min.y() = std::max(ext_min.y(), ey[k + 2]);
      ext_max.y() = std::min(ext_max.y(), ey[k + 3]);
    }
    // Native pixel size in metres at the centre.
    double px[3] = {xc, xc + std::abs(gt[1]), xc};
    double py[3] = {yc, yc, yc + std::abs(gt[5])};
    if (!to_local->Transform(3, px, py)) throw fail("cannot project the DEM centre");
    native_res = std::min(std::hypot(px[1] - px[0], py[1] - py[0]),
                          std::hypot(px[2] - px[0], py[2] - py[0]));
  } else {
    const double hx = (w - 1) / 2.0 * std::abs(gt[1]) * unit;
    const double hy = (h - 1) / 2.0 * std::abs(gt[5]) * unit;
    ext_min = Eigen::Vector2d(-hx, -hy);
    ext_max = Eigen::Vector2d(hx, hy);
    native_res = std::min(std::abs(gt[1]), std::abs(gt[5])) * unit;
  }
  if (!(ext_max.array() > ext_min.array()).all() || !ext_min.allFinite() || !ext_max.allFinite()) {
    throw fail("DEM has no usable extent");
  }
  if (opt.crop) {
    ext_min = ext_min.cwiseMax(opt.roi_min);
    ext_max = ext_max.cwiseMin(opt.roi_max);
    if (!(ext_max.array() > ext_min.array()).all())
      throw fail("crop region does not overlap the DEM");
  }
  const double res = opt.resolution > 0.0 ? opt.resolution : native_res;
  if (!(res > 0.0) || !std::isfinite(res)) throw fail("cannot determine a resolution");
  const double ncols = std::floor((ext_max.x() - ext_min.x()) / res + 1e-9) + 1.0;
  const double nrows = std::floor((ext_max.y() - ext_min.y()) / res + 1e-9) + 1.0;
  if (ncols < 2.0 || nrows < 2.0) {
    std::ostringstream s;
    s << "resolution " << res << " m is coarser than the DEM extent (" << ext_max.x() - ext_min.x()
      << " x " << ext_max.y() - ext_min.y() << " m)";
    throw fail(s.str());
  }
  if (ncols * nrows > static_cast<double>(opt.max_cells)) {
    std::ostringstream s;
    s << "resolution " << res << " m would give " << ncols << " x " << nrows << " cells (limit "
      << opt.max_cells << ")";
    throw fail(s.str());
  }
  const int cols = static_cast<int>(ncols);
  const int rows = static_cast<int>(nrows);
  const Eigen::Vector2d origin(
      ext_min.x() + 0.5 * ((ext_max.x() - ext_min.x()) - (cols - 1) * res),
      ext_min.y() + 0.5 * ((ext_max.y() - ext_min.y()) - (rows - 1) * res));

  // Box-prefilter when downsampling by 2x or more (odd width, so the box stays centred on
  // its pixel), then sample bilinearly.
  const int f = static_cast<int>(std::floor(res / native_res + 1e-9));
  const int k = f >= 2 ? 2 * (f / 2) + 1 : 1;
  const std::vector<double> src = k >= 2 ? box_filter(z, w, h, k) : z;
  std::vector<float> heights(static_cast<std::size_t>(cols) * static_cast<std::size_t>(rows));
  std::vector<double> bx(static_cast<std::size_t>(cols));
  std::vector<double> by(static_cast<std::size_t>(cols));
  for (int r = 0; r < rows; ++r) {
    const double y = origin.y() + r * res;
    for (int c = 0; c < cols; ++c) {
      bx[static_cast<std::size_t>(c)] = origin.x() + c * res;
      by[static_cast<std::size_t>(c)] = y;
    }
    if (to_geo) {
      if (!to_geo->Transform(cols, bx.data(), by.data()))
        throw fail("cannot map the local grid to the DEM's CRS");
    } else {
      for (int c = 0; c < cols; ++c) {
        bx[static_cast<std::size_t>(c)] = xc + bx[static_cast<std::size_t>(c)] / unit;
        by[static_cast<std::size_t>(c)] = yc + by[static_cast<std::size_t>(c)] / unit;
      }
    }
    for (int c = 0; c < cols; ++c) {
      const double px = (bx[static_cast<std::size_t>(c)] - gt[0]) / gt[1] - 0.5;
      const double py = (by[static_cast<std::size_t>(c)] - gt[3]) / gt[5] - 0.5;
      heights[static_cast<std::size_t>(r) * static_cast<std::size_t>(cols) +
              static_cast<std::size_t>(c)] = static_cast<float>(bilinear(src, w, h, px, py));
    }
  }

  Terrain t;
  t.heightmap = Heightmap(cols, rows, res, origin, std::move(heights));
  t.crs = info.crs;
  t.source = name;
  if (info_out) *info_out = info;
  return t;
}

}  // namespace msh::terrain
