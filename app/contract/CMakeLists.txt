# The contract's files (shared/docs/contract.md): angles.csv, events.csv and
# summary.json formatted in one place for analyze and the device; pure
# formatting, no I/O.
add_library(stridecam_contract STATIC
  angles_csv.cpp
  events_csv.cpp
  line_builder.cpp
  session_summary_json.cpp
  summary_json.cpp
  summary_keys.cpp
)
target_link_libraries(stridecam_contract PUBLIC stridecam_core stridecam_body stridecam_gait)
