#!/bin/sh
# Rebuilds hirise-like-nodata.tif (see make_nodata_dem.py) with GDAL's command-line tools
# (Debian gdal-bin): UTM zone 11N (EPSG:32611), Float32, deflate-compressed, nodata kept.
set -e
cd "$(dirname "$0")"
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
python3 make_nodata_dem.py "$tmp/dem.asc"
gdal_translate -q -of GTiff -ot Float32 -a_srs EPSG:32611 \
  -a_nodata -3.4028226550889045e+38 -co COMPRESS=DEFLATE -co PREDICTOR=3 \
  "$tmp/dem.asc" hirise-like-nodata.tif
