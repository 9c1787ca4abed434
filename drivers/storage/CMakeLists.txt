# Session records: atomic whole files, buffered append files with periodic
# flush, the session folder store with commit and crash recovery.
add_library(stridecam_storage STATIC
  atomic_file.cpp
  append_file.cpp
  buffered_appender.cpp
  session_store.cpp
  staged_directory.cpp
)
target_link_libraries(stridecam_storage PUBLIC stridecam_core)
