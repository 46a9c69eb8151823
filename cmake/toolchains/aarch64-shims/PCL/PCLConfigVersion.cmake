include(${CMAKE_CURRENT_LIST_DIR}/../MshShim.cmake)
msh_shim_version(1.13.0 SAME_MAJOR)
