// The real RBDS001 treadmill trial (Fukuchi, Fukuchi & Duarte 2017, PeerJ
// 5:e3298, CC BY 4.0) as test input: marker heights of the feet at 150 Hz and
// the force-plate events, read from ../shared/data/fukuchi-rbds001/.
#pragma once

#include <map>
#include <string>
#include <vector>

#include "algo/gait/gait_events.hpp"

namespace stridecam::testing {

struct MarkerTable {
  double rate_hz = 0;
  std::vector<std::string> names;                      // column names
  std::map<std::string, std::vector<double>> columns;  // NaN = marker not seen
  const std::vector<double>& column(const std::string& name) const { return columns.at(name); }
  std::size_t frames() const { return columns.empty() ? 0 : columns.begin()->second.size(); }
};

std::string fukuchi_dir();
bool fukuchi_available();
MarkerTable load_markers(const std::string& csv_path);
// Force-plate events in the contract's sense, sorted by time.
std::vector<GaitEvent> load_force_plate_events(const std::string& csv_path);

// One sagittal joint angle's mean cycle (101 points, 0..100 % of the cycle)
// from RBDS001processed.txt, e.g. column "RkneeAngZ35".
std::vector<double> load_mean_cycle(const std::string& column);

// Matches each truth event to the nearest detection of the same side and
// type within tolerance_s; reports |dt| of matches and the unmatched counts.
struct EventMatch {
  std::vector<double> errors_s;  // detected - truth
  int missed = 0, false_events = 0;
  double mae_s() const;
  double mean_s() const;
};
EventMatch match_events(const std::vector<GaitEvent>& truth, const std::vector<GaitEvent>& found,
                        double tolerance_s, double from_s, double to_s);

}  // namespace stridecam::testing
