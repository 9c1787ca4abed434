stridecam_add_test(NAME allocation_guard_test SOURCES allocation_guard_test.cpp
                   LIBS stridecam_allocation_guard)
