find_package(GDAL CONFIG REQUIRED)
msh_test(terrain_tests
  SOURCES terrain_generator_test.cpp hazard_map_test.cpp ray_caster_test.cpp dem_importer_test.cpp
          terrain_images_test.cpp heightmap_ray_caster_reference_test.cpp
  LIBS msh_terrain GDAL::GDAL)

# `msh terrain --dem` and a scenario over a DEM: the source's extent and elevation are printed,
# the nodata share is a warning, and a bad DEM is exit 2 naming the file (and, for a DEM the
# scenario names but that does not exist, the scenario's file:line:col).
if(TARGET msh)
  set(_dem ${CMAKE_SOURCE_DIR}/scenarios/data/dems/hirise-like-nodata.tif)
  add_test(NAME cli.terrain_dem_reports_source_and_nodata
    COMMAND bash -c "\"$@\" 2>&1; echo \"rc=$?\"" _ $<TARGET_FILE:msh> terrain --dem ${_dem}
            --no-octree)
  set_tests_properties(cli.terrain_dem_reports_source_and_nodata PROPERTIES LABELS unit
    PASS_REGULAR_EXPRESSION "warn.*hirise-like-nodata.tif: 50.7 % of the source pixels are nodata \\(4377 of 8640\\).*96 x 90 px of 5 x 5 CRS units, extent 393000 .. 393480 x 3782000 .. 3782450 \\(480.0 x 450.0 m\\).*elevation [0-9.]+ .. [0-9.]+ m.*nodata 4377 px.*2.50 m on the west.*unknown [0-9]+ heightmap cells.*rc=0")
  add_test(NAME cli.terrain_dem_missing_exits_2
    COMMAND bash -c "\"$@\" 2>&1; echo \"rc=$?\"" _ $<TARGET_FILE:msh> terrain --dem
            ${CMAKE_CURRENT_BINARY_DIR}/no-such-dem.tif --no-octree)
  set_tests_properties(cli.terrain_dem_missing_exits_2 PROPERTIES LABELS unit
    PASS_REGULAR_EXPRESSION "no-such-dem.tif: file not found.*rc=2")
  # dem-nodata.yaml with absolute paths, over a DEM that is not a raster / does not exist.
  file(READ ${CMAKE_SOURCE_DIR}/scenarios/data/dem-nodata.yaml _scn)
  string(REPLACE "../../" "${CMAKE_SOURCE_DIR}/" _scn "${_scn}")
  string(REPLACE "plans/" "${CMAKE_SOURCE_DIR}/scenarios/data/plans/" _scn "${_scn}")
  file(WRITE ${CMAKE_CURRENT_BINARY_DIR}/not-a-dem.tif "this is not a raster\n")
  string(REPLACE "dems/hirise-like-nodata.tif" "${CMAKE_CURRENT_BINARY_DIR}/not-a-dem.tif"
         _bad "${_scn}")
  file(WRITE ${CMAKE_CURRENT_BINARY_DIR}/bad-dem-scenario.yaml "${_bad}")
  string(REPLACE "dems/hirise-like-nodata.tif" "${CMAKE_CURRENT_BINARY_DIR}/no-such-dem.tif"
         _missing "${_scn}")
  file(WRITE ${CMAKE_CURRENT_BINARY_DIR}/missing-dem-scenario.yaml "${_missing}")
  add_test(NAME cli.run_bad_dem_exits_2
    COMMAND bash -c "\"$@\" 2>&1; echo \"rc=$?\"" _ $<TARGET_FILE:msh> run
            ${CMAKE_CURRENT_BINARY_DIR}/bad-dem-scenario.yaml)
  set_tests_properties(cli.run_bad_dem_exits_2 PROPERTIES LABELS unit
    PASS_REGULAR_EXPRESSION "not-a-dem.tif: unsupported or unreadable raster format.*rc=2")
  add_test(NAME cli.run_missing_dem_exits_2
    COMMAND bash -c "\"$@\" 2>&1; echo \"rc=$?\"" _ $<TARGET_FILE:msh> run
            ${CMAKE_CURRENT_BINARY_DIR}/missing-dem-scenario.yaml)
  set_tests_properties(cli.run_missing_dem_exits_2 PROPERTIES LABELS unit
    PASS_REGULAR_EXPRESSION "missing-dem-scenario.yaml:[0-9]+:[0-9]+: .*no-such-dem.tif.*rc=2")
endif()
