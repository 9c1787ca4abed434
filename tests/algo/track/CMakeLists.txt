stridecam_add_test(NAME track_kernels_test
                   SOURCES union_mismatch_test.cpp polygon_raster_test.cpp
                           swarm_optimizer_test.cpp contract_angles_test.cpp
                           leg_identity_test.cpp
                   LIBS stridecam_track)
stridecam_add_test(NAME leg_labelling_test SOURCES leg_labelling_test.cpp LIBS stridecam_track)
stridecam_add_test(NAME belt_direction_test SOURCES belt_direction_test.cpp LIBS stridecam_track)
stridecam_add_test(NAME ankle_slack_test SOURCES ankle_slack_test.cpp LIBS stridecam_track)
stridecam_add_test(NAME joint_bounds_test SOURCES joint_bounds_test.cpp tracker_bounds_test.cpp
                   LIBS stridecam_track)
stridecam_add_test(NAME tracker_test SOURCES tracker_test.cpp tracker_range_search_test.cpp
                   LIBS stridecam_track stridecam_allocation_guard)
stridecam_add_test(NAME fit_quality_test SOURCES fit_quality_test.cpp LIBS stridecam_track)
stridecam_add_test(NAME tracker_mocap_test SOURCES tracker_mocap_test.cpp
                   LIBS stridecam_track stridecam_synth OFFLINE)
