stridecam_add_test(NAME tracked_undistortion_test SOURCES tracked_undistortion_test.cpp
                   LIBS stridecam_pipeline)
stridecam_add_test(NAME stance_foot_keep_out_test SOURCES stance_foot_keep_out_test.cpp
                   LIBS stridecam_pipeline)
