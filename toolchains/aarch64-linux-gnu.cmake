# Cross-compiles for 64-bit ARM Linux (Raspberry Pi 4 / 5) with Debian's
# g++-aarch64-linux-gnu and the arm64 multiarch libraries; tests run under
# qemu-user. Nothing here names a path of one particular machine: the sysroot
# is "/" (multiarch) unless STRIDECAM_SYSROOT says otherwise.
set(CMAKE_SYSTEM_NAME Linux)
set(CMAKE_SYSTEM_PROCESSOR aarch64)

set(STRIDECAM_TRIPLE aarch64-linux-gnu)
set(CMAKE_C_COMPILER ${STRIDECAM_TRIPLE}-gcc)
set(CMAKE_CXX_COMPILER ${STRIDECAM_TRIPLE}-g++)
set(CMAKE_LIBRARY_ARCHITECTURE ${STRIDECAM_TRIPLE})

if(NOT DEFINED STRIDECAM_SYSROOT)
  set(STRIDECAM_SYSROOT "/" CACHE PATH "Root holding the aarch64 libraries (multiarch: /)")
endif()
if(NOT STRIDECAM_SYSROOT STREQUAL "/")
  set(CMAKE_SYSROOT ${STRIDECAM_SYSROOT})
endif()

# Pi 4 (Cortex-A72) is the oldest target: code must run there.
set(STRIDECAM_ARM_CPU cortex-a72 CACHE STRING "qemu -cpu and -mtune target")
set(CMAKE_CXX_FLAGS_INIT "-mcpu=${STRIDECAM_ARM_CPU}")
set(CMAKE_C_FLAGS_INIT "-mcpu=${STRIDECAM_ARM_CPU}")

find_program(STRIDECAM_QEMU qemu-aarch64 REQUIRED)
set(CMAKE_CROSSCOMPILING_EMULATOR ${STRIDECAM_QEMU} -cpu ${STRIDECAM_ARM_CPU} -L ${STRIDECAM_SYSROOT})

# pkg-config must look at the arm64 .pc files only.
set(ENV{PKG_CONFIG_LIBDIR}
    "${STRIDECAM_SYSROOT}/usr/lib/${STRIDECAM_TRIPLE}/pkgconfig:${STRIDECAM_SYSROOT}/usr/share/pkgconfig")
set(ENV{PKG_CONFIG_SYSROOT_DIR} "")

set(CMAKE_FIND_ROOT_PATH_MODE_PROGRAM NEVER)
set(CMAKE_FIND_ROOT_PATH_MODE_LIBRARY ONLY)
set(CMAKE_FIND_ROOT_PATH_MODE_INCLUDE BOTH)
set(CMAKE_FIND_ROOT_PATH_MODE_PACKAGE ONLY)
