stridecam_add_test(NAME body_model_test
                   SOURCES proportional_model_test.cpp model_text_format_test.cpp
                   LIBS stridecam_body)
stridecam_add_test(NAME angle_wrap_test SOURCES angle_wrap_test.cpp LIBS stridecam_body)
