add_subdirectory(camera)
