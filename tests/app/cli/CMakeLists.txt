stridecam_add_test(NAME analyze_command_test SOURCES analyze_command_test.cpp LIBS stridecam_app)
target_compile_definitions(analyze_command_test PRIVATE STRIDECAM_BINARY="$<TARGET_FILE:stridecam>")
add_dependencies(analyze_command_test stridecam)
if(STRIDECAM_OFFLINE_TOOLS)
  target_link_libraries(analyze_command_test PRIVATE stridecam::opencv_videoio stridecam_synth)
endif()

stridecam_add_test(NAME option_parser_test SOURCES option_parser_test.cpp LIBS stridecam_cli_options)
target_compile_definitions(option_parser_test PRIVATE STRIDECAM_BINARY="$<TARGET_FILE:stridecam>")
add_dependencies(option_parser_test stridecam)

stridecam_add_test(NAME decode_command_test SOURCES decode_command_test.cpp LIBS stridecam_app)
target_compile_definitions(decode_command_test PRIVATE STRIDECAM_BINARY="$<TARGET_FILE:stridecam>")
add_dependencies(decode_command_test stridecam)

if(STRIDECAM_OFFLINE_TOOLS)
  stridecam_add_test(NAME analyze_rerun_test SOURCES analyze_rerun_test.cpp
                     LIBS stridecam_app stridecam_synth)
  target_compile_definitions(analyze_rerun_test PRIVATE STRIDECAM_BINARY="$<TARGET_FILE:stridecam>")
  add_dependencies(analyze_rerun_test stridecam)
endif()
