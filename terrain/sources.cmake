# msh_terrain sources and dependencies (included by terrain/CMakeLists.txt).
find_package(GDAL CONFIG REQUIRED)
find_package(octomap REQUIRED)
find_package(OpenCV REQUIRED COMPONENTS core imgproc imgcodecs)
list(APPEND MSH_TERRAIN_SOURCES
  ${CMAKE_CURRENT_LIST_DIR}/terrain_generator.cpp
  ${CMAKE_CURRENT_LIST_DIR}/hazard_map.cpp
  ${CMAKE_CURRENT_LIST_DIR}/heightmap_ray_caster.cpp
  ${CMAKE_CURRENT_LIST_DIR}/octree_terrain.cpp
  ${CMAKE_CURRENT_LIST_DIR}/dem_importer.cpp
  ${CMAKE_CURRENT_LIST_DIR}/terrain_images.cpp)
# OctoMap, GDAL and OpenCV stay private: no public terrain header includes them (pimpl).
list(APPEND MSH_TERRAIN_PRIVATE_DEPS GDAL::GDAL octomap octomath ${OpenCV_LIBS})
