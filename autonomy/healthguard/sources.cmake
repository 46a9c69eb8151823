# Healthguard (and the ParameterServer in autonomy/params.cpp, which needs yaml-cpp).
find_package(yaml-cpp REQUIRED)
foreach(f healthguard.cpp)
  if(EXISTS ${CMAKE_CURRENT_LIST_DIR}/${f})
    list(APPEND MSH_AUTONOMY_SOURCES ${CMAKE_CURRENT_LIST_DIR}/${f})
  endif()
endforeach()
list(APPEND MSH_AUTONOMY_DEPS yaml-cpp)
