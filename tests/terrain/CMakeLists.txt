find_package(GDAL CONFIG REQUIRED)
msh_test(terrain_tests
  SOURCES terrain_generator_test.cpp hazard_map_test.cpp ray_caster_test.cpp dem_importer_test.cpp
          terrain_images_test.cpp heightmap_ray_caster_reference_test.cpp
  LIBS msh_terrain GDAL::GDAL)
