stridecam_add_test(NAME body_model_test
                   SOURCES proportional_model_test.cpp model_text_format_test.cpp
                   LIBS stridecam_body)
