cmake_minimum_required(VERSION 3.25)
project(stridecam VERSION 0.1.0 LANGUAGES C CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)

if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE RelWithDebInfo CACHE STRING "" FORCE)
endif()

include(toolchains/dependencies.cmake)

# Offline features (video files through FFmpeg, image files, camera
# calibration, the synthetic-video generator, benchmarks on video) need OpenCV
# modules that Debian cannot co-install for arm64. The board binary builds
# without them; on the host they are on.
option(STRIDECAM_OFFLINE_TOOLS "Build features that need OpenCV videoio/imgcodecs/calib3d"
       ${STRIDECAM_HAVE_OPENCV_OFFLINE})
if(STRIDECAM_OFFLINE_TOOLS AND NOT STRIDECAM_HAVE_OPENCV_OFFLINE)
  message(FATAL_ERROR "STRIDECAM_OFFLINE_TOOLS needs OpenCV videoio, imgcodecs and calib3d")
endif()
option(STRIDECAM_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)

# Real data for tests and benchmarks lives beside the checkout, read-only.
set(STRIDECAM_SHARED_DIR "${PROJECT_SOURCE_DIR}/../shared" CACHE PATH "shared/ folder with data/")

add_library(stridecam_build_flags INTERFACE)
target_compile_options(stridecam_build_flags INTERFACE -Wall -Wextra -Wpedantic -Wshadow
                                                       -Wconversion -Wno-sign-conversion)
# No fused multiply-add by the compiler's choice: GCC fuses a * b + c on
# arm64 and not on x86-64-v2, so a float fit (the segmenter's brightness, its
# noise levels) rounded differently and the arm64 build's masks drifted from
# the host's by a pixel. Written-out fmas (NEON intrinsics) are unaffected.
target_compile_options(stridecam_build_flags INTERFACE -ffp-contract=off)
if(CMAKE_SYSTEM_PROCESSOR MATCHES "x86_64|AMD64")
  # 128-bit vectors like NEON: SIMDe maps NEON onto SSE4.2.
  target_compile_options(stridecam_build_flags INTERFACE -march=x86-64-v2)
endif()
if(STRIDECAM_SANITIZE)
  # -O1: ASan's own advice for usable speed (a Debug build at -O0 tracked ~5 frames/s);
  # assertions stay on, the build type is still Debug.
  target_compile_options(stridecam_build_flags INTERFACE -fsanitize=address,undefined
                                                         -fno-sanitize-recover=all -fno-omit-frame-pointer
                                                         -O1)
  target_link_options(stridecam_build_flags INTERFACE -fsanitize=address,undefined)
endif()
target_compile_definitions(stridecam_build_flags INTERFACE
  STRIDECAM_VERSION="${PROJECT_VERSION}"
  $<$<BOOL:${STRIDECAM_OFFLINE_TOOLS}>:STRIDECAM_OFFLINE_TOOLS=1>)

enable_testing()

add_subdirectory(algo)
add_subdirectory(drivers)
add_subdirectory(board)
add_subdirectory(app)
add_subdirectory(tests)
