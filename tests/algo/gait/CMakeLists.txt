# Real-data helpers: the RBDS001 trial (markers, force-plate events, mean cycles).
add_library(stridecam_gait_test_data STATIC fukuchi_trial.cpp)
target_link_libraries(stridecam_gait_test_data PUBLIC stridecam_gait)
target_compile_definitions(stridecam_gait_test_data PRIVATE STRIDECAM_SHARED_DIR="${STRIDECAM_SHARED_DIR}")

stridecam_add_test(NAME smoothing_spline_test SOURCES smoothing_spline_test.cpp LIBS stridecam_gait)
stridecam_add_test(NAME fixed_lag_smoother_test SOURCES fixed_lag_smoother_test.cpp
                   LIBS stridecam_gait stridecam_allocation_guard)
stridecam_add_test(NAME smoothing_accuracy_test SOURCES smoothing_accuracy_test.cpp
                   LIBS stridecam_gait stridecam_gait_test_data)
stridecam_add_test(NAME gait_events_test SOURCES fukuchi_events_test.cpp gait_events_test.cpp
                   LIBS stridecam_gait stridecam_gait_test_data)
stridecam_add_test(NAME far_leg_repair_test SOURCES far_leg_repair_test.cpp far_leg_pose_test.cpp
                   LIBS stridecam_gait stridecam_allocation_guard)
stridecam_add_test(NAME stride_parameters_test SOURCES stride_parameters_test.cpp LIBS stridecam_gait)
stridecam_add_test(NAME live_gait_detector_test SOURCES live_gait_detector_test.cpp
                   LIBS stridecam_gait stridecam_gait_test_data stridecam_allocation_guard)
