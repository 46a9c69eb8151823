#include "terrain/dem_importer.hpp"

#include <gdal_priv.h>
#include <gtest/gtest.h>
#include <ogr_spatialref.h>
#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <functional>
#include <numbers>
#include <string>
#include <vector>

namespace msh::terrain {
namespace {

namespace fs = std::filesystem;

// Mars equirectangular, as HiRISE DTMs are projected (IAU 2000 Mars sphere, R = 3396.19 km,
// Seidelmann et al. 2002, Celest. Mech. Dyn. Astr. 82, 83-111).
constexpr const char* kMarsEqc =
    "+proj=eqc +lat_ts=0 +lon_0=0 +x_0=0 +y_0=0 +R=3396190 +units=m +no_defs";
constexpr const char* kMarsLonLat = "+proj=longlat +R=3396190 +no_defs";
constexpr double kMarsRadius = 3396190.0;
// WGS84 (NIMA TR8350.2, 3rd ed., 2000): a = 6378137 m, 1/f = 298.257223563.
constexpr double kWgs84A = 6378137.0;
constexpr double kWgs84F = 1.0 / 298.257223563;

class DemImport : public ::testing::Test {
 protected:
  void SetUp() override {
    GDALAllRegister();
    dir_ = fs::temp_directory_path() /
           ("msh_dem_" + std::to_string(::getpid()) + "_" +
            ::testing::UnitTest::GetInstance()->current_test_info()->name());
    fs::remove_all(dir_);
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }

  // Writes a one-band Float32 raster; z(c, r) with row 0 at the top (north-up when gt[5] < 0).
  fs::path write(const std::string& driver, const std::string& name, int w, int h,
                 const double gt[6], const char* srs, const std::function<double(int, int)>& z,
                 const double* nodata = nullptr) {
    const fs::path p = dir_ / name;
    GDALDriver* mem = GetGDALDriverManager()->GetDriverByName("MEM");
    GDALDataset* ds = mem->Create("", w, h, 1, GDT_Float32, nullptr);
    if (gt != nullptr) ds->SetGeoTransform(const_cast<double*>(gt));
    if (srs != nullptr) {
      OGRSpatialReference s;
      EXPECT_EQ(s.SetFromUserInput(srs), OGRERR_NONE);
      ds->SetSpatialRef(&s);
    }
    std::vector<float> v(static_cast<std::size_t>(w) * static_cast<std::size_t>(h));
    for (int r = 0; r < h; ++r) {
      for (int c = 0; c < w; ++c)
        v[static_cast<std::size_t>(r * w + c)] = static_cast<float>(z(c, r));
    }
    GDALRasterBand* b = ds->GetRasterBand(1);
    if (nodata != nullptr) b->SetNoDataValue(*nodata);
    EXPECT_EQ(b->RasterIO(GF_Write, 0, 0, w, h, v.data(), w, h, GDT_Float32, 0, 0, nullptr),
              CE_None);
    GDALDriver* drv = GetGDALDriverManager()->GetDriverByName(driver.c_str());
    GDALDataset* out = drv->CreateCopy(p.string().c_str(), ds, FALSE, nullptr, nullptr, nullptr);
    EXPECT_NE(out, nullptr) << driver;
    GDALClose(out);
    GDALClose(ds);
    return p;
  }

  fs::path text(const std::string& name, const std::string& content) {
    const fs::path p = dir_ / name;
    std::ofstream(p, std::ios::binary) << content;
    return p;
  }

  fs::path dir_;
};

// Pseudo-random but reproducible heights, to catch any shift or flip in a round trip.
double pattern(int c, int r) {
  return -2500.0 + 0.37 * c - 0.21 * r + 0.5 * std::sin(0.7 * c) * std::cos(1.3 * r);
}

// Meridian arc from latitude a to b [deg] on an ellipsoid: integral of the meridian radius of
// curvature M = a (1 - e^2) / (1 - e^2 sin^2 phi)^(3/2) (e.g. Torge & Mueller, Geodesy, 4th ed.,
// sec. 4.1), by Simpson's rule.
double meridian_arc(double semi_major, double flattening, double lat_a, double lat_b) {
  const double e2 = flattening * (2.0 - flattening);
  const int n = 2000;
  const double pa = lat_a * std::numbers::pi / 180.0;
  const double pb = lat_b * std::numbers::pi / 180.0;
  const double hstep = (pb - pa) / n;
  double sum = 0.0;
  for (int i = 0; i <= n; ++i) {
    const double s = std::sin(pa + i * hstep);
    const double m = semi_major * (1.0 - e2) / std::pow(1.0 - e2 * s * s, 1.5);
    sum += m * (i == 0 || i == n ? 1.0 : (i % 2 == 1 ? 4.0 : 2.0));
  }
  return sum * hstep / 3.0;
}

TEST(Geodesy, MeridianArcMatchesThePublishedDegreeLength) {
  // One degree of latitude at the equator on WGS84: 110 574.3 m (e.g. NGA/NIMA TR8350.2 tables;
  // the classical value 110.574 km).
  EXPECT_NEAR(meridian_arc(kWgs84A, kWgs84F, 0.0, 1.0), 110574.3, 0.1);
}

TEST_F(DemImport, GeoTiffProjectedRoundTripIsExactAtNativeResolution) {
  const double gt[6] = {100000.0, 1.0, 0.0, -50000.0, 0.0, -1.0};
  const fs::path p = write("GTiff", "eqc.tif", 40, 30, gt, kMarsEqc, pattern);
  DemInfo info;
  const Terrain t = DemImporter().import(p, &info);
  EXPECT_EQ(info.driver, "GTiff");
  EXPECT_FALSE(info.geographic);
  EXPECT_NEAR(info.body_radius, kMarsRadius, 1e-6);
  EXPECT_EQ(t.heightmap.cols(), 40);
  EXPECT_EQ(t.heightmap.rows(), 30);
  EXPECT_DOUBLE_EQ(t.heightmap.resolution(), 1.0);
  EXPECT_NEAR(info.center_crs.x(), 100020.0, 1e-9);
  EXPECT_NEAR(info.center_crs.y(), -50015.0, 1e-9);
  EXPECT_NEAR(t.heightmap.min_xy().x(), -19.5, 1e-9);
  EXPECT_NEAR(t.heightmap.max_xy().y(), 14.5, 1e-9);
  for (int r = 0; r < 30; ++r) {
    for (int c = 0; c < 40; ++c) {
      // Heightmap rows grow north; raster rows grow south.
      ASSERT_EQ(t.heightmap.cell(c, 29 - r), static_cast<float>(pattern(c, r))) << c << "," << r;
    }
  }
}

TEST_F(DemImport, ResampleAndCrop) {
  const double gt[6] = {0.0, 0.5, 0.0, 100.0, 0.0, -0.5};
  auto ramp = [](int c, int r) { return 10.0 + 0.2 * c + 0.1 * r; };
  const fs::path p = write("GTiff", "ramp.tif", 81, 61, gt, kMarsEqc, ramp);
  // Local frame: x = E - 20.25, y = N - 84.75 (the raster's centre); pixel centre E = 0.25 + 0.5 c.
  auto truth = [](double x, double y) {
    const double c = (x + 20.25 - 0.25) / 0.5;
    const double r = (100.0 - 0.25 - (y + 84.75)) / 0.5;
    return 10.0 + 0.2 * c + 0.1 * r;
  };
  DemImportOptions o;
  o.resolution = 1.0;  // 2x coarser: box-prefiltered; a linear ramp stays exact inside
  const Terrain coarse = DemImporter(o).import(p);
  EXPECT_EQ(coarse.heightmap.cols(), 41);
  EXPECT_EQ(coarse.heightmap.rows(), 31);
  for (int r = 2; r < 29; ++r) {
    for (int c = 2; c < 39; ++c) {
      const Eigen::Vector2d xy = coarse.heightmap.cell_center(c, r);
      ASSERT_NEAR(coarse.heightmap.cell(c, r), truth(xy.x(), xy.y()), 1e-4);
    }
  }
  o.resolution = 0.25;  // finer: bilinear
  const Terrain fine = DemImporter(o).import(p);
  EXPECT_EQ(fine.heightmap.cols(), 161);
  EXPECT_NEAR(fine.heightmap.height_at(3.1, -2.7), truth(3.1, -2.7), 1e-4);
  o.resolution = 0.0;
  o.crop = true;
  o.roi_min = Eigen::Vector2d(-5.0, -4.0);
  o.roi_max = Eigen::Vector2d(5.0, 40.0);  // clipped to the DEM's north edge at 15 m
  const Terrain crop = DemImporter(o).import(p);
  EXPECT_EQ(crop.heightmap.cols(), 21);
  EXPECT_EQ(crop.heightmap.rows(), 39);
  EXPECT_NEAR(crop.heightmap.min_xy().x(), -5.0, 1e-9);
  EXPECT_NEAR(crop.heightmap.max_xy().y(), 15.0, 1e-9);
  EXPECT_NEAR(crop.heightmap.height_at(1.0, 2.0), truth(1.0, 2.0), 1e-4);
}

// Geographic WGS84 DEM at the equator, lat and lon ramps in the heights: the local frame must
// put each latitude at its meridian-arc distance north of the centre and each longitude at
// a * dlon east (the equator is a geodesic).
TEST_F(DemImport, GeographicToMetricMatchesGeodesicDistances) {
  const double px = 0.0002;  // [deg] ~ 22 m
  const double gt[6] = {10.0, px, 0.0, 0.01, 0.0, -px};
  const int n = 100;  // lon 10.0..10.02, lat 0.01..-0.01 (pixel edges); centre (10.01, 0)
  auto lat_of = [&](int r) { return 0.01 - (r + 0.5) * px; };
  auto lon_of = [&](int c) { return 10.0 + (c + 0.5) * px; };
  const fs::path plat =
      write("GTiff", "lat.tif", n, n, gt, "EPSG:4326", [&](int, int r) { return lat_of(r) * 1e5; });
  const fs::path plon = write("GTiff", "lon.tif", n, n, gt, "EPSG:4326",
                              [&](int c, int) { return (lon_of(c) - 10.01) * 1e5; });
  DemImportOptions o;
  o.resolution = 10.0;
  DemInfo info;
  const Terrain tl = DemImporter(o).import(plat, &info);
  EXPECT_TRUE(info.geographic);
  EXPECT_NEAR(info.center_crs.x(), 10.01, 1e-12);
  EXPECT_NEAR(info.center_crs.y(), 0.0, 1e-12);
  EXPECT_NEAR(info.body_radius, kWgs84A, 1e-6);
  // The pixel centres span 0.0198 deg of latitude (2189.37 m of meridian): the 10 m grid
  // covers all of it but less than one cell.
  const double span = tl.heightmap.max_xy().y() - tl.heightmap.min_xy().y();
  const double arc = 2.0 * meridian_arc(kWgs84A, kWgs84F, 0.0, 0.0099);
  EXPECT_LE(span, arc);
  EXPECT_GT(span, arc - 10.0);
  for (double y : {-1000.0, -400.0, 250.0, 900.0}) {
    const double lat = tl.heightmap.height_at(0.0, y) / 1e5;
    EXPECT_NEAR(meridian_arc(kWgs84A, kWgs84F, 0.0, lat), y, 0.02) << y;
  }
  const Terrain tn = DemImporter(o).import(plon);
  for (double x : {-1000.0, -300.0, 500.0, 1050.0}) {
    const double dlon = tn.heightmap.height_at(x, 0.0) / 1e5;
    // 1 deg of longitude on the WGS84 equator = a pi / 180 = 111 319.49 m.
    EXPECT_NEAR(kWgs84A * dlon * std::numbers::pi / 180.0, x, 0.02) << x;
  }
  EXPECT_NEAR(kWgs84A * std::numbers::pi / 180.0, 111319.49, 0.01);
}

TEST_F(DemImport, GeographicMarsSphere) {
  const double px = 0.001;                                // [deg] ~ 59.3 m on Mars
  const double gt[6] = {137.0, px, 0.0, -4.5, 0.0, -px};  // Gale crater region
  const fs::path p = write("GTiff", "mars_ll.tif", 41, 41, gt, kMarsLonLat,
                           [&](int, int r) { return (-4.5 - (r + 0.5) * px + 4.52) * 1e5; });
  const Terrain t = DemImporter().import(p);
  // Native resolution: one pixel of latitude = R * 0.001 deg = 59.2747 m.
  EXPECT_NEAR(
      t.heightmap.resolution(),
      kMarsRadius * px * std::numbers::pi / 180.0 * std::cos(4.52 * std::numbers::pi / 180.0), 1.0);
  const double lat_c = -4.5 - 20.5 * px;
  for (double y : {-900.0, 700.0}) {
    const double lat = t.heightmap.height_at(0.0, y) / 1e5 - 4.52;
    EXPECT_NEAR(kMarsRadius * (lat - lat_c) * std::numbers::pi / 180.0, y, 0.05) << y;
  }
}

TEST_F(DemImport, AsciiGridNodataIsFilledFromNeighboursNeverZero) {
  const double gt[6] = {500.0, 2.0, 0.0, 800.0, 0.0, -2.0};
  const double nodata = -9999.0;
  auto z = [&](int c, int r) {
    if (c == 0 && r == 0) return nodata;                       // corner
    if (c == 10 && r == 4) return nodata;                      // isolated
    if (c >= 4 && c <= 6 && r >= 8 && r <= 10) return nodata;  // 3 x 3 hole
    return 100.0 + 1.0 * c + 2.0 * r;
  };
  const fs::path p = write("AAIGrid", "grid.asc", 20, 15, gt, nullptr, z, &nodata);
  DemInfo info;
  const Terrain t = DemImporter().import(p, &info);
  EXPECT_EQ(info.driver, "AAIGrid");
  EXPECT_TRUE(info.has_nodata);
  EXPECT_EQ(info.nodata_filled, 11);
  EXPECT_EQ(t.heightmap.cols(), 20);
  EXPECT_DOUBLE_EQ(t.heightmap.resolution(), 2.0);
  const Eigen::Vector2d range = t.heightmap.height_range();
  EXPECT_GE(range.x(), 100.0);  // never 0, never -9999
  EXPECT_LE(range.y(), 100.0 + 19 + 28);
  // Isolated cell: the mean of its 8 neighbours on a linear ramp is the ramp itself.
  EXPECT_NEAR(t.heightmap.cell(10, 14 - 4), 100.0 + 10 + 8, 1e-4);
  // Hole: filled values lie within the ramp's values around it.
  for (int r = 8; r <= 10; ++r) {
    for (int c = 4; c <= 6; ++c) {
      const float v = t.heightmap.cell(c, 14 - r);
      EXPECT_GT(v, 100.0 + 3 + 14 - 1e-3);
      EXPECT_LT(v, 100.0 + 7 + 22 + 1e-3);
    }
  }
  EXPECT_EQ(t.heightmap.cell(5, 14 - 15 + 15), t.heightmap.cell(5, 14));
  EXPECT_NEAR(t.heightmap.cell(3, 14 - 2), 100.0 + 3 + 4, 1e-4);  // valid cells untouched
}

// PDS3 .IMG with an attached label as HiRISE DTMs ship (GDAL's PDS driver cannot create PDS3,
// so the fixture is written by hand: label padded to whole records, then raw PC_REAL rows).
std::string pds3_label(int w, int h, int label_records, int file_records) {
  std::ostringstream s;
  s << "PDS_VERSION_ID = PDS3\r\n"
    << "RECORD_TYPE = FIXED_LENGTH\r\n"
    << "RECORD_BYTES = " << w * 4 << "\r\n"
    << "FILE_RECORDS = " << file_records << "\r\n"
    << "LABEL_RECORDS = " << label_records << "\r\n"
    << "^IMAGE = " << label_records + 1 << "\r\n"
    << "OBJECT = IMAGE_MAP_PROJECTION\r\n"
    << "  MAP_PROJECTION_TYPE = \"EQUIRECTANGULAR\"\r\n"
    << "  A_AXIS_RADIUS = 3396.19 <KM>\r\n"
    << "  B_AXIS_RADIUS = 3396.19 <KM>\r\n"
    << "  C_AXIS_RADIUS = 3396.19 <KM>\r\n"
    << "  COORDINATE_SYSTEM_NAME = PLANETOCENTRIC\r\n"
    << "  POSITIVE_LONGITUDE_DIRECTION = EAST\r\n"
    << "  CENTER_LATITUDE = 0.0 <DEG>\r\n"
    << "  CENTER_LONGITUDE = 180.0 <DEG>\r\n"
    << "  LINE_FIRST_PIXEL = 1\r\n"
    << "  LINE_LAST_PIXEL = " << h << "\r\n"
    << "  SAMPLE_FIRST_PIXEL = 1\r\n"
    << "  SAMPLE_LAST_PIXEL = " << w << "\r\n"
    << "  MAP_SCALE = 1.0 <METERS/PIXEL>\r\n"
    << "  MAP_RESOLUTION = 59274.7 <PIX/DEG>\r\n"
    << "  LINE_PROJECTION_OFFSET = 1000.5 <PIXEL>\r\n"
    << "  SAMPLE_PROJECTION_OFFSET = -2000.5 <PIXEL>\r\n"
    << "END_OBJECT = IMAGE_MAP_PROJECTION\r\n"
    << "OBJECT = IMAGE\r\n"
    << "  LINES = " << h << "\r\n"
    << "  LINE_SAMPLES = " << w << "\r\n"
    << "  BANDS = 1\r\n"
    << "  SAMPLE_TYPE = PC_REAL\r\n"
    << "  SAMPLE_BITS = 32\r\n"
    << "  MISSING_CONSTANT = 16#FF7FFFFB#\r\n"
    << "END_OBJECT = IMAGE\r\n"
    << "END\r\n";
  std::string label = s.str();
  label.resize(static_cast<std::size_t>(label_records * w * 4), ' ');
  return label;
}

fs::path write_pds3(const fs::path& p, int w, int h, int rows_written,
                    const std::function<float(int, int)>& z) {
  std::ofstream out(p, std::ios::binary);
  const int label_records = 12;
  out << pds3_label(w, h, label_records, label_records + h);
  for (int r = 0; r < rows_written; ++r) {
    for (int c = 0; c < w; ++c) {
      const float v = z(c, r);
      out.write(reinterpret_cast<const char*>(&v), sizeof v);
    }
  }
  return p;
}

TEST_F(DemImport, Pds3ImgAsHiriseShipsIt) {
  // HiRISE DTM nodata: 16#FF7FFFFB# = -3.4028226550889045e38 as an IEEE float.
  std::uint32_t bits = 0xFF7FFFFBU;
  float missing = 0.0F;
  std::memcpy(&missing, &bits, sizeof missing);
  auto z = [&](int c, int r) {
    return (c == 7 && r == 5) ? missing : static_cast<float>(pattern(c, r));
  };
  const fs::path p = write_pds3(dir_ / "dtm.IMG", 32, 24, 24, z);
  DemInfo info;
  const Terrain t = DemImporter().import(p, &info);
  EXPECT_EQ(info.driver, "PDS");
  EXPECT_EQ(t.heightmap.cols(), 32);
  EXPECT_EQ(t.heightmap.rows(), 24);
  EXPECT_NEAR(t.heightmap.resolution(), 1.0, 1e-9);
  EXPECT_NEAR(info.body_radius, kMarsRadius, 1.0);
  EXPECT_EQ(info.nodata_filled, 1);
  EXPECT_EQ(t.heightmap.cell(3, 23 - 9), static_cast<float>(pattern(3, 9)));
  const float filled = t.heightmap.cell(7, 23 - 5);
  EXPECT_GT(filled, -2600.0F);
  EXPECT_LT(filled, -2400.0F);
}

TEST_F(DemImport, Pds4RoundTrip) {
  const double gt[6] = {2000.0, 1.0, 0.0, 3000.0, 0.0, -1.0};
  const fs::path p = write("PDS4", "dtm.xml", 16, 12, gt, kMarsEqc, pattern);
  DemInfo info;
  const Terrain t = DemImporter().import(p, &info);
  EXPECT_EQ(info.driver, "PDS4");
  EXPECT_EQ(t.heightmap.cell(5, 11 - 3), static_cast<float>(pattern(5, 3)));
}

TEST_F(DemImport, Isis3CubeRoundTrip) {
  const double gt[6] = {-500.0, 2.0, 0.0, 700.0, 0.0, -2.0};
  const fs::path p = write("ISIS3", "dtm.cub", 18, 14, gt, kMarsEqc, pattern);
  DemInfo info;
  const Terrain t = DemImporter().import(p, &info);
  EXPECT_EQ(info.driver, "ISIS3");
  EXPECT_DOUBLE_EQ(t.heightmap.resolution(), 2.0);
  EXPECT_EQ(t.heightmap.cell(11, 13 - 6), static_cast<float>(pattern(11, 6)));
}

// Malformed inputs: every one a DemError naming the file, never a crash or partial result.
TEST_F(DemImport, MalformedInputsAreClearErrors) {
  const double gt[6] = {0.0, 1.0, 0.0, 10.0, 0.0, -1.0};
  const double rot[6] = {0.0, 1.0, 0.2, 10.0, 0.1, -1.0};
  const double nodata = -9999.0;
  const fs::path good = write("GTiff", "good.tif", 10, 10, gt, kMarsEqc, pattern);
  std::string truncated_bytes;
  {
    const fs::path big = write("GTiff", "big.tif", 200, 200, gt, kMarsEqc, pattern);
    std::ifstream in(big, std::ios::binary);
    truncated_bytes.assign(std::istreambuf_iterator<char>(in), {});
    truncated_bytes.resize(truncated_bytes.size() / 2);
  }
  struct Case {
    std::string what;
    fs::path path;
    DemImportOptions options;
    std::string expect;
  };
  DemImportOptions tiny;
  tiny.resolution = 1e-6;
  DemImportOptions nan_res;
  nan_res.resolution = std::nan("");
  DemImportOptions negative;
  negative.resolution = -1.0;
  DemImportOptions coarse;
  coarse.resolution = 50.0;
  DemImportOptions huge;
  huge.resolution = 0.001;
  huge.max_cells = 1000000;
  DemImportOptions off;
  off.crop = true;
  off.roi_min = Eigen::Vector2d(100, 100);
  off.roi_max = Eigen::Vector2d(200, 200);
  DemImportOptions inverted;
  inverted.crop = true;
  inverted.roi_min = Eigen::Vector2d(1, 1);
  inverted.roi_max = Eigen::Vector2d(-1, 2);
  const std::vector<Case> cases{
      {"missing file", dir_ / "nope.tif", {}, "file not found"},
      {"directory", dir_, {}, "not a regular file"},
      {"empty file", text("empty.tif", ""), {}, "unsupported or unreadable"},
      {"text file", text("notes.tif", "this is not a raster\n"), {}, "unsupported or unreadable"},
      {"truncated GeoTIFF", text("cut.tif", truncated_bytes), {}, ""},
      {"no georeferencing", write("GTiff", "nogeo.tif", 10, 10, nullptr, nullptr, pattern), {}, ""},
      {"rotated geotransform",
       write("GTiff", "rot.tif", 10, 10, rot, kMarsEqc, pattern),
       {},
       "rotated"},
      {"all nodata",
       write(
           "AAIGrid", "void.asc", 8, 8, gt, nullptr, [&](int, int) { return nodata; }, &nodata),
       {},
       "every cell is nodata"},
      {"1x1 raster",
       write("GTiff", "one.tif", 1, 1, gt, kMarsEqc, pattern),
       {},
       "need at least 2x2"},
      {"garbage in ASCII grid",
       text("bad.asc", "ncols 3\nnrows 2\nxllcorner 0\nyllcorner 0\ncellsize 1\n1 2 x\n"),
       {},
       ""},
      {"PDS3 raster shorter than its label says",
       write_pds3(dir_ / "short.IMG", 32, 24, 3, [](int, int) { return 1.0F; }),
       {},
       ""},
      {"resolution too fine", good, tiny, "absurd resolution"},
      {"resolution NaN", good, nan_res, "absurd resolution"},
      {"resolution negative", good, negative, "absurd resolution"},
      {"resolution coarser than the DEM", good, coarse, "coarser than the DEM extent"},
      {"too many cells", good, huge, "cells (limit"},
      {"crop outside", good, off, "does not overlap"},
      {"crop inverted", good, inverted, "min < max"},
  };
  for (const Case& c : cases) {
    SCOPED_TRACE(c.what);
    try {
      (void)DemImporter(c.options).import(c.path);
      ADD_FAILURE() << "no error for " << c.what;
    } catch (const DemError& e) {
      const std::string msg = e.what();
      EXPECT_NE(msg.find(c.path.string()), std::string::npos) << msg;
      if (!c.expect.empty()) {
        EXPECT_NE(msg.find(c.expect), std::string::npos) << msg;
      }
    }
  }
  // No georeferencing names the problem (GTiff without a geotransform).
  try {
    (void)DemImporter().import(dir_ / "nogeo.tif");
  } catch (const DemError& e) {
    EXPECT_NE(std::string(e.what()).find("georeferencing"), std::string::npos) << e.what();
  }
}

// Nodata through resampling: a cell is unknown exactly when its bilinear (and, downsampling,
// box) support holds a nodata pixel; the heights there are a fill, never unknown-as-terrain.
TEST_F(DemImport, NodataMaskFollowsTheResampling) {
  const double gt[6] = {1000.0, 1.0, 0.0, 2000.0, 0.0, -1.0};
  const double nodata = -32768.0;
  // A 4 x 3 px hole at columns 10..13, raster rows 5..7 (heightmap rows 29-7 .. 29-5).
  auto hole = [](int c, int r) { return c >= 10 && c <= 13 && r >= 5 && r <= 7; };
  auto z = [&](int c, int r) { return hole(c, r) ? nodata : 50.0 + 0.1 * c; };
  const fs::path p = write("GTiff", "hole.tif", 40, 30, gt, kMarsEqc, z, &nodata);
  // Native: the mask is the source's validity, cell for cell.
  DemInfo info;
  const Terrain t = DemImporter().import(p, &info);
  ASSERT_EQ(t.known.size(), 40U * 30U);
  for (int r = 0; r < 30; ++r) {
    for (int c = 0; c < 40; ++c)
      ASSERT_EQ(t.is_known(c, 29 - r), !hole(c, r)) << c << "," << r;
  }
  EXPECT_EQ(info.nodata_filled, 12);
  EXPECT_EQ(info.unknown_cells, 12);
  EXPECT_NEAR(info.nodata_fraction, 12.0 / 1200.0, 1e-12);
  // Half-metre cells: a cell is unknown iff one of the (up to) 4 pixels it interpolates from
  // with a non-zero weight is nodata. Source pixel (c, r) has its centre at local
  // x = c - 19.5, y = 14.5 - r.
  DemImportOptions fine;
  fine.resolution = 0.5;
  DemInfo fi;
  const Terrain tf = DemImporter(fine).import(p, &fi);
  std::int64_t unknown = 0;
  for (int r = 0; r < tf.heightmap.rows(); ++r) {
    for (int c = 0; c < tf.heightmap.cols(); ++c) {
      const Eigen::Vector2d xy = tf.heightmap.cell_center(c, r);
      const double px = xy.x() + 19.5;
      const double py = 14.5 - xy.y();
      bool touches = false;
      for (int sy = static_cast<int>(std::floor(py)); sy <= static_cast<int>(std::ceil(py)); ++sy) {
        for (int sx = static_cast<int>(std::floor(px)); sx <= static_cast<int>(std::ceil(px)); ++sx)
          touches = touches || hole(sx, sy);
      }
      ASSERT_EQ(tf.is_known(c, r), !touches) << xy.transpose();
      unknown += touches ? 1 : 0;
    }
  }
  EXPECT_EQ(fi.unknown_cells, unknown);
  EXPECT_GT(unknown, 12 * 4);  // the hole grew by the interpolation support, never shrank
  // Downsampling 3x: the 3 x 3 box prefilter spreads the hole by one pixel more; a cell two
  // boxes away is known.
  DemImportOptions coarse;
  coarse.resolution = 3.0;
  const Terrain tc = DemImporter(coarse).import(p);
  ASSERT_FALSE(tc.known.empty());
  for (int r = 0; r < tc.heightmap.rows(); ++r) {
    for (int c = 0; c < tc.heightmap.cols(); ++c) {
      const Eigen::Vector2d xy = tc.heightmap.cell_center(c, r);
      const double px = xy.x() + 19.5;
      const double py = 14.5 - xy.y();
      // Distance in pixels from the hole's box [10, 13] x [5, 7].
      const double dx = std::max({10.0 - px, px - 13.0, 0.0});
      const double dy = std::max({5.0 - py, py - 7.0, 0.0});
      if (dx == 0.0 && dy == 0.0) {
        EXPECT_FALSE(tc.is_known(c, r)) << xy.transpose();
      }
      if (std::max(dx, dy) >= 3.0) {
        EXPECT_TRUE(tc.is_known(c, r)) << xy.transpose();
      }
    }
  }
}

TEST_F(DemImport, ReportsTheSourcesExtentElevationAndBorder) {
  const double gt[6] = {393000.0, 5.0, 0.0, 3782450.0, 0.0, -5.0};
  auto z = [](int c, int r) { return 340.0 + 0.5 * c + 0.25 * r; };
  const fs::path p = write("GTiff", "utm.tif", 24, 18, gt, "EPSG:32611", z);
  DemInfo info;
  const Terrain t = DemImporter().import(p, &info);
  EXPECT_TRUE(info.has_crs);
  EXPECT_TRUE(t.known.empty());  // no nodata: every cell known, no mask kept
  EXPECT_NEAR(info.source_min_crs.x(), 393000.0, 1e-6);
  EXPECT_NEAR(info.source_max_crs.x(), 393120.0, 1e-6);
  EXPECT_NEAR(info.source_min_crs.y(), 3782360.0, 1e-6);
  EXPECT_NEAR(info.source_max_crs.y(), 3782450.0, 1e-6);
  EXPECT_NEAR(info.source_size_m.x(), 120.0, 1e-9);
  EXPECT_NEAR(info.source_size_m.y(), 90.0, 1e-9);
  EXPECT_NEAR(info.source_elevation.x(), 340.0, 1e-4);
  EXPECT_NEAR(info.source_elevation.y(), 340.0 + 0.5 * 23 + 0.25 * 17, 1e-4);
  // The grid spans the pixel centres: half a 5 m pixel of the source on each side is outside.
  EXPECT_NEAR(info.border_m.x(), 2.5, 1e-9);
  EXPECT_NEAR(info.border_m.y(), 2.5, 1e-9);
  EXPECT_NEAR(t.heightmap.max_xy().x() - t.heightmap.min_xy().x(), 115.0, 1e-9);
  // A resolution that does not divide the extent: the remainder is split over both sides.
  DemImportOptions o;
  o.resolution = 2.0;
  DemInfo ri;
  const Terrain tr = DemImporter(o).import(p, &ri);
  EXPECT_NEAR(2.0 * ri.border_m.x() + (tr.heightmap.cols() - 1) * 2.0, 120.0, 1e-9);
  EXPECT_GT(ri.border_m.x(), 2.5);
  const std::vector<std::string> lines = describe_source(info);
  ASSERT_EQ(lines.size(), 3U);
  EXPECT_NE(lines[0].find("393000 .. 393120"), std::string::npos) << lines[0];
  EXPECT_NE(lines[0].find("120.0 x 90.0 m"), std::string::npos) << lines[0];
  EXPECT_NE(lines[1].find("340.000 .. "), std::string::npos) << lines[1];
  EXPECT_NE(lines[2].find("2.50 m"), std::string::npos) << lines[2];
  EXPECT_TRUE(info.warnings.empty()) << info.warnings.front();
}

bool has_warning(const DemInfo& info, const std::string& what) {
  return std::any_of(info.warnings.begin(), info.warnings.end(),
                     [&](const std::string& w) { return w.find(what) != std::string::npos; });
}

TEST_F(DemImport, WarnsOnNodataImplausibleReliefAndNoCrs) {
  const double gt[6] = {393000.0, 5.0, 0.0, 3782450.0, 0.0, -5.0};
  const double nodata = -9999.0;
  // Half the pixels nodata (the west half).
  auto half = [&](int c, int) { return c < 10 ? nodata : 350.0; };
  DemInfo a;
  (void)DemImporter().import(write("GTiff", "half.tif", 20, 10, gt, "EPSG:32611", half, &nodata),
                             &a);
  EXPECT_NEAR(a.nodata_fraction, 0.5, 1e-12);
  EXPECT_TRUE(has_warning(a, "50.0 % of the source pixels are nodata (100 of 200)"));
  EXPECT_TRUE(has_warning(a, "unknown ground"));
  EXPECT_EQ(a.warnings.size(), 1U);
  // 30 km of relief in 100 m: feet read as metres, or a fill value left unmasked.
  auto cliff = [](int c, int) { return c == 0 ? -20000.0 : 10000.0; };
  DemInfo b;
  (void)DemImporter().import(write("GTiff", "cliff.tif", 20, 10, gt, "EPSG:32611", cliff), &b);
  EXPECT_TRUE(has_warning(b, "relief 30.0 km")) << (b.warnings.empty() ? "" : b.warnings[0]);
  // Relief under the limit: no warning (Valles Marineris-like 7 km).
  auto deep = [](int c, int) { return c == 0 ? -7000.0 : 0.0; };
  DemInfo c;
  (void)DemImporter().import(write("GTiff", "deep.tif", 20, 10, gt, "EPSG:32611", deep), &c);
  EXPECT_TRUE(c.warnings.empty());
  // No CRS: said; with a lon/lat-looking geotransform, said louder.
  DemInfo d;
  (void)DemImporter().import(write("GTiff", "nocrs.tif", 20, 10, gt, nullptr, deep), &d);
  EXPECT_FALSE(d.has_crs);
  EXPECT_TRUE(has_warning(d, "no CRS"));
  EXPECT_FALSE(has_warning(d, "degrees"));
  const double deg[6] = {137.4, 1e-4, 0.0, -4.5, 0.0, -1e-4};
  DemInfo e;
  (void)DemImporter().import(write("GTiff", "deg.tif", 20, 10, deg, nullptr, deep), &e);
  EXPECT_TRUE(has_warning(e, "look like longitude/latitude degrees"));
}

}  // namespace
}  // namespace msh::terrain
