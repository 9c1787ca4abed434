stridecam_add_test(NAME board_test SOURCES board_test.cpp LIBS stridecam_board)
