# One place for compiler flags shared by every target of the project.
add_library(laserslam_flags INTERFACE)
target_compile_options(laserslam_flags INTERFACE
  -Wall -Wextra -Wpedantic -Wshadow -Wnon-virtual-dtor -Wold-style-cast -Wcast-align
  -Woverloaded-virtual -Wnull-dereference -Wimplicit-fallthrough)
if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU" AND CMAKE_CXX_COMPILER_VERSION VERSION_LESS 13)
  # GCC 12 reports false -Wrestrict errors inside std::string's operator+ at -O2/-O3
  # (GCC bug 105329); the warning is fixed in GCC 13.
  target_compile_options(laserslam_flags INTERFACE -Wno-restrict)
endif()
if(CMAKE_UNITY_BUILD AND CMAKE_CXX_COMPILER_ID STREQUAL "GNU")
  # -Wsubobject-linkage guards a class in a header from members of anonymous-namespace types.
  # A unity build includes every .cc into one unit, so GCC takes each file for a header and flags
  # every pimpl whose state type is file-local. The file-by-file builds keep the warning.
  target_compile_options(laserslam_flags INTERFACE -Wno-subobject-linkage)
endif()
if(LASERSLAM_WERROR)
  target_compile_options(laserslam_flags INTERFACE -Werror)
endif()
if(LASERSLAM_SANITIZE)
  target_compile_options(laserslam_flags INTERFACE
    -fsanitize=address,undefined -fno-sanitize-recover=all -fno-omit-frame-pointer)
  target_link_options(laserslam_flags INTERFACE -fsanitize=address,undefined)
endif()
