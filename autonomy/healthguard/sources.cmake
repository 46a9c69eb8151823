# Healthguard.
foreach(f healthguard.cpp energy_model.cpp)
  if(EXISTS ${CMAKE_CURRENT_LIST_DIR}/${f})
    list(APPEND MSH_AUTONOMY_SOURCES ${CMAKE_CURRENT_LIST_DIR}/${f})
  endif()
endforeach()
