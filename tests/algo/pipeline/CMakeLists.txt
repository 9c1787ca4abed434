stridecam_add_test(NAME tracked_undistortion_test SOURCES tracked_undistortion_test.cpp
                   LIBS stridecam_pipeline)
