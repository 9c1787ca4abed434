# Device drivers: one device class per folder, each an interface + real + fake.
# They know nothing of algo/ beyond its vocabulary types (algo/core).
add_subdirectory(camera)
add_subdirectory(gpio)
add_subdirectory(storage)
add_subdirectory(serial)
