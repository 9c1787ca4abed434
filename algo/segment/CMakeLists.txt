add_library(stridecam_segment STATIC
  background_model.cpp
  background_model_kernels.cpp
  belt_slope_from_scene.cpp
  bit_morphology.cpp
  blob_labeller.cpp
  chroma_model.cpp
  cue_kernels.cpp
  luma_downsampler.cpp
  mask_kernels.cpp
  noise_floor.cpp
  segmenter.cpp
  segmenter_background_samples.cpp
  segmenter_cues.cpp
  segmenter_stages.cpp
)
target_link_libraries(stridecam_segment PUBLIC stridecam_core stridecam_image)
