stridecam_add_test(NAME buffered_appender_test SOURCES buffered_appender_test.cpp
                   LIBS stridecam_storage)
stridecam_add_test(NAME session_store_test SOURCES session_store_test.cpp LIBS stridecam_storage)
stridecam_add_test(NAME staged_directory_test SOURCES staged_directory_test.cpp
                   LIBS stridecam_storage)
