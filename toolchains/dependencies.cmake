# The project's third-party libraries, as imported targets with one name on
# every build (host and arm64 cross). All come from Debian 12 packages; the
# arm64 OpenCV ships without pkg-config/CMake files, so OpenCV is found by
# header and library name on both builds, the same way.
include_guard(GLOBAL)
find_package(PkgConfig REQUIRED)
find_package(Threads REQUIRED)

# --- OpenCV 4.6 -------------------------------------------------------------
find_path(STRIDECAM_OPENCV_INCLUDE opencv2/core.hpp PATH_SUFFIXES opencv4 REQUIRED)
find_path(STRIDECAM_OPENCV_ARCH_INCLUDE opencv2/cvconfig.h
          PATHS /usr/include/${CMAKE_LIBRARY_ARCHITECTURE}/opencv4 REQUIRED)

function(stridecam_opencv_module module)
  find_library(STRIDECAM_OPENCV_${module}_LIB opencv_${module})
  if(NOT STRIDECAM_OPENCV_${module}_LIB)
    return()
  endif()
  add_library(stridecam::opencv_${module} UNKNOWN IMPORTED GLOBAL)
  set_target_properties(stridecam::opencv_${module} PROPERTIES
    IMPORTED_LOCATION "${STRIDECAM_OPENCV_${module}_LIB}"
    INTERFACE_INCLUDE_DIRECTORIES "${STRIDECAM_OPENCV_INCLUDE};${STRIDECAM_OPENCV_ARCH_INCLUDE}")
endfunction()

foreach(module core imgproc video videoio imgcodecs calib3d)
  stridecam_opencv_module(${module})
endforeach()
foreach(module core imgproc video)
  if(NOT TARGET stridecam::opencv_${module})
    message(FATAL_ERROR "OpenCV module '${module}' not found: run toolchains/setup-debian12.sh")
  endif()
endforeach()
target_link_libraries(stridecam::opencv_imgproc INTERFACE stridecam::opencv_core)
target_link_libraries(stridecam::opencv_video INTERFACE stridecam::opencv_imgproc)

# Modules that cannot be co-installed for arm64 (they would remove the host
# OpenCV): offline features that need them are behind STRIDECAM_OFFLINE_TOOLS.
set(STRIDECAM_HAVE_OPENCV_OFFLINE ON)
foreach(module videoio imgcodecs calib3d)
  if(NOT TARGET stridecam::opencv_${module})
    set(STRIDECAM_HAVE_OPENCV_OFFLINE OFF)
  endif()
endforeach()

# --- libcamera 0.0.3, libgpiod 1.6 ------------------------------------------
pkg_check_modules(LIBCAMERA REQUIRED IMPORTED_TARGET GLOBAL libcamera)
pkg_check_modules(LIBGPIOD REQUIRED IMPORTED_TARGET GLOBAL libgpiod)
add_library(stridecam::libcamera ALIAS PkgConfig::LIBCAMERA)
add_library(stridecam::gpiod ALIAS PkgConfig::LIBGPIOD)

# --- Eigen 3.4, SIMDe --------------------------------------------------------
find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_path(STRIDECAM_SIMDE_INCLUDE simde/arm/neon.h REQUIRED)
add_library(stridecam::simde INTERFACE IMPORTED GLOBAL)
set_target_properties(stridecam::simde PROPERTIES INTERFACE_INCLUDE_DIRECTORIES "${STRIDECAM_SIMDE_INCLUDE}")

# --- nanopb 0.4.7 -------------------------------------------------------------
find_path(STRIDECAM_NANOPB_INCLUDE pb.h PATH_SUFFIXES nanopb REQUIRED)
find_library(STRIDECAM_NANOPB_LIB protobuf-nanopb REQUIRED)
add_library(stridecam::nanopb UNKNOWN IMPORTED GLOBAL)
set_target_properties(stridecam::nanopb PROPERTIES
  IMPORTED_LOCATION "${STRIDECAM_NANOPB_LIB}"
  INTERFACE_INCLUDE_DIRECTORIES "${STRIDECAM_NANOPB_INCLUDE}")
find_program(STRIDECAM_NANOPB_GENERATOR NAMES nanopb_generator nanopb_generator.py REQUIRED)

# --- GoogleTest, Google Benchmark --------------------------------------------
find_package(GTest REQUIRED)
find_package(benchmark REQUIRED)
