// libFuzzer target: DEM import (GDAL reads the raster; msh handles what GDAL reports: the
// geotransform, nodata, size, units) on arbitrary bytes, written as an ESRI ASCII grid or a
// GeoTIFF (the first byte picks). Property: a DEM that cannot be used ends in a DemError (a
// msh::config::InputError naming the file) and nothing else; one that imports has a finite
// heightmap.
#include <unistd.h>

#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <fstream>
#include <string>

#include "config/input_error.hpp"
#include "terrain/dem_importer.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  if (size < 1) return 0;
  const std::string base = "/tmp/msh-fuzz-dem-" + std::to_string(::getpid());
  const std::string path = base + (data[0] % 2 == 0 ? ".asc" : ".tif");
  {
    std::ofstream out(path, std::ios::binary | std::ios::trunc);
    out.write(reinterpret_cast<const char*>(data + 1), static_cast<std::streamsize>(size - 1));
  }
  msh::terrain::DemImportOptions options;
  options.max_cells = 512LL * 512LL;  // keep each run small
  try {
    const msh::terrain::Terrain t = msh::terrain::DemImporter(options).import(path);
    const auto& hm = t.heightmap;
    for (int r = 0; r < hm.rows(); ++r)
      for (int c = 0; c < hm.cols(); ++c)
        if (!std::isfinite(hm.cell(c, r))) std::abort();
  } catch (const msh::config::InputError&) {
    // refused with a clear error
  }
  return 0;
}
