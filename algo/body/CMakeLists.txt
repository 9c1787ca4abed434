add_library(stridecam_body STATIC
  body_model.cpp
  model_from_labels.cpp
  model_text_format.cpp
  proportional_model.cpp
)
target_link_libraries(stridecam_body PUBLIC stridecam_core)
target_compile_options(stridecam_body PRIVATE -ffp-contract=off)
