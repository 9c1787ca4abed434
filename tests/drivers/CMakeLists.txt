add_subdirectory(camera)
add_subdirectory(serial)
add_subdirectory(gpio)
add_subdirectory(storage)
