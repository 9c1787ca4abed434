// The link sub-commands (issue 7): `decode` reads a stridecam stream from a
// serial port, pty or capture file and prints its messages; `replay` runs the
// pipeline on a recorded video and streams it on a serial port as the device
// would. Each runs with argv[0] = its own name and returns the exit status.
#pragma once

namespace stridecam::cli {

int run_decode_command(int argc, char** argv);
int run_replay_command(int argc, char** argv);

inline constexpr const char* kDecodeSynopsis =
    "PORT|FILE|- [--format csv|json] [--baud N] [--idle-exit S]";
inline constexpr const char* kDecodeSummary =
    "print the messages of a stridecam stream (serial port, pty or capture file); "
    "reports CRC errors and resyncs";
inline constexpr const char* kReplaySynopsis =
    "VIDEO --serial PORT [--baud N] [--fps F] [--as-fast-as-possible] [--capture FILE]";
inline constexpr const char* kReplaySummary =
    "run the pipeline on a recorded video and stream it on a serial port as the device would";

}  // namespace stridecam::cli
