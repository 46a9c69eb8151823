# Each sub-area of the autonomy has its own test folder.
foreach(sub bt fsm healthguard mission params coordinator nodes lsd)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${sub}/CMakeLists.txt)
    add_subdirectory(${sub})
  endif()
endforeach()
