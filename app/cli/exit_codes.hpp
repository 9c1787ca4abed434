// The exit statuses every `stridecam` sub-command returns.
#pragma once

namespace stridecam::cli {

inline constexpr int kExitOk = 0;
inline constexpr int kExitFailure = 1;  // the work could not be done (bad input file, device)
inline constexpr int kExitUsage = 2;    // the command line itself is wrong

}  // namespace stridecam::cli
