# What the shims' <Package>Config.cmake and <Package>ConfigVersion.cmake files share.

# The version check of a shim's <Package>ConfigVersion.cmake: the shim provides `version` and
# satisfies any request up to it (with SAME_MAJOR: of the same major version only), exactly
# when equal.
macro(msh_shim_version version)
  set(PACKAGE_VERSION ${version})
  string(REGEX MATCH "^[0-9]+" _msh_shim_major ${version})
  if(PACKAGE_FIND_VERSION VERSION_GREATER PACKAGE_VERSION OR
     ("${ARGN}" STREQUAL "SAME_MAJOR" AND NOT PACKAGE_FIND_VERSION_MAJOR EQUAL _msh_shim_major))
    set(PACKAGE_VERSION_COMPATIBLE FALSE)
  else()
    set(PACKAGE_VERSION_COMPATIBLE TRUE)
    if(PACKAGE_FIND_VERSION STREQUAL PACKAGE_VERSION)
      set(PACKAGE_VERSION_EXACT TRUE)
    endif()
  endif()
endmacro()

# The imported shared library `target` at `lib` (once), with the include directories that
# follow, if any.
function(msh_shim_library target lib)
  if(NOT TARGET ${target})
    add_library(${target} SHARED IMPORTED)
    set_target_properties(${target} PROPERTIES IMPORTED_LOCATION ${lib})
    if(ARGN)
      set_target_properties(${target} PROPERTIES INTERFACE_INCLUDE_DIRECTORIES "${ARGN}")
    endif()
  endif()
endfunction()
