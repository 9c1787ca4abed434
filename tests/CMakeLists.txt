# Tests mirror the source tree. Each test binary is one CTest test; on the
# aarch64 preset CTest runs it through qemu-aarch64 (CMAKE_CROSSCOMPILING_EMULATOR).

add_library(stridecam_allocation_guard STATIC support/allocation_guard.cpp)
target_link_libraries(stridecam_allocation_guard PUBLIC stridecam_core)

add_library(stridecam_run_command STATIC support/run_command.cpp)
target_link_libraries(stridecam_run_command PUBLIC stridecam_core)
target_compile_definitions(stridecam_run_command PRIVATE STRIDECAM_TEST_TMP_DIR="${CMAKE_BINARY_DIR}/test-tmp")
if(CMAKE_CROSSCOMPILING_EMULATOR)
  list(JOIN CMAKE_CROSSCOMPILING_EMULATOR " " emulator)
  target_compile_definitions(stridecam_run_command PRIVATE STRIDECAM_TEST_EMULATOR="${emulator}")
endif()

add_library(stridecam_test_support INTERFACE)
target_link_libraries(stridecam_test_support INTERFACE stridecam_core stridecam_run_command
                                                       GTest::gtest GTest::gtest_main)
target_compile_definitions(stridecam_test_support INTERFACE
  STRIDECAM_SHARED_DIR="${STRIDECAM_SHARED_DIR}"
  STRIDECAM_TEST_TMP_DIR="${CMAKE_BINARY_DIR}/test-tmp")

# stridecam_add_test(NAME <name> SOURCES <files...> [LIBS <targets...>] [OFFLINE])
# OFFLINE: needs the host-only OpenCV modules; skipped where they are absent.
function(stridecam_add_test)
  cmake_parse_arguments(T "OFFLINE" "NAME" "SOURCES;LIBS" ${ARGN})
  if(T_OFFLINE AND NOT STRIDECAM_OFFLINE_TOOLS)
    return()
  endif()
  add_executable(${T_NAME} ${T_SOURCES})
  target_link_libraries(${T_NAME} PRIVATE stridecam_test_support ${T_LIBS})
  add_test(NAME ${T_NAME} COMMAND ${T_NAME})
  # libcamera style: a test that finds no hardware or data exits 77 = skipped.
  set_tests_properties(${T_NAME} PROPERTIES SKIP_RETURN_CODE 77)
endfunction()

add_subdirectory(support)
add_subdirectory(algo)
add_subdirectory(app)
add_subdirectory(drivers)
add_subdirectory(board)
add_subdirectory(e2e/viewer)
add_subdirectory(fuzz)
add_subdirectory(synth)  # the library everywhere, the tool and its tests offline only
if(STRIDECAM_OFFLINE_TOOLS)
  add_subdirectory(bench)
endif()
# The silhouettes' digests of a y4m clip, in every build (host = arm64 check).
add_executable(stridecam-segment-masks bench/segment_masks.cpp)
target_link_libraries(stridecam-segment-masks PRIVATE stridecam_segment stridecam_track stridecam_y4m)

# The layering of the source tree (which folder may include which).
add_test(NAME layering_test COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/layering_test.sh ${PROJECT_SOURCE_DIR})
