include(${CMAKE_CURRENT_LIST_DIR}/../MshShim.cmake)
msh_shim_version(4.6.0 SAME_MAJOR)
