# The contract's files as analyze and the device write them, byte for byte.
stridecam_add_test(NAME contract_files_test
                   SOURCES angles_csv_test.cpp events_csv_test.cpp line_builder_test.cpp
                           summary_json_test.cpp
                   LIBS stridecam_contract stridecam_allocation_guard)
