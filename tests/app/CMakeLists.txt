add_subdirectory(cli)
add_subdirectory(protocol)
add_subdirectory(device)
add_subdirectory(analyze)
