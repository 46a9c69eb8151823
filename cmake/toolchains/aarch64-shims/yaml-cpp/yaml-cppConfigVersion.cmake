include(${CMAKE_CURRENT_LIST_DIR}/../MshShim.cmake)
msh_shim_version(0.7.0)
