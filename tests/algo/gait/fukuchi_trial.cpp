#include "tests/algo/gait/fukuchi_trial.hpp"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <limits>
#include <sstream>

namespace stridecam::testing {
namespace {

std::vector<std::string> split(const std::string& line, char sep) {
  std::vector<std::string> out;
  std::string field;
  std::istringstream in(line);
  while (std::getline(in, field, sep))
    out.push_back(field);
  if (!line.empty() && line.back() == sep) out.emplace_back();
  return out;
}

double to_number(const std::string& s) {
  if (s.empty()) return std::numeric_limits<double>::quiet_NaN();
  return std::strtod(s.c_str(), nullptr);
}

}  // namespace

std::string fukuchi_dir() {
  return std::string(STRIDECAM_SHARED_DIR) + "/data/fukuchi-rbds001";
}

bool fukuchi_available() {
  return std::filesystem::exists(fukuchi_dir() + "/RBDS001runT35_markers.csv");
}

MarkerTable load_markers(const std::string& csv_path) {
  MarkerTable table;
  std::ifstream in(csv_path);
  std::string line;
  std::getline(in, line);
  table.names = split(line, ',');
  std::vector<std::vector<double>*> cols;
  for (const std::string& n : table.names)
    cols.push_back(&table.columns[n]);
  while (std::getline(in, line)) {
    const auto fields = split(line, ',');
    for (std::size_t i = 0; i < cols.size(); ++i)
      cols[i]->push_back(i < fields.size() ? to_number(fields[i]) : NAN);
  }
  const auto& t = table.column("time");
  table.rate_hz = static_cast<double>(t.size() - 1) / (t.back() - t.front());
  return table;
}

std::vector<GaitEvent> load_force_plate_events(const std::string& csv_path) {
  std::vector<GaitEvent> events;
  std::ifstream in(csv_path);
  std::string line;
  while (std::getline(in, line)) {
    if (line.empty() || line[0] == '#' || line.rfind("step", 0) == 0) continue;
    const auto f = split(line, ',');
    const Side side = f[1] == "R" ? kRight : kLeft;
    events.push_back({side, GaitEventType::kFootStrike, to_number(f[2]), 0});
    events.push_back({side, GaitEventType::kToeOff, to_number(f[3]), 0});
  }
  std::sort(events.begin(), events.end(),
            [](const GaitEvent& a, const GaitEvent& b) { return a.time_s < b.time_s; });
  return events;
}

std::vector<double> load_mean_cycle(const std::string& column) {
  std::ifstream in(fukuchi_dir() + "/RBDS001processed.txt");
  std::string line;
  std::getline(in, line);
  const auto names = split(line, '\t');
  std::size_t index = 0;
  while (index < names.size() && names[index] != column)
    ++index;
  std::vector<double> values;
  while (std::getline(in, line)) {
    const auto f = split(line, '\t');
    if (index < f.size()) values.push_back(to_number(f[index]));
  }
  return values;
}

double EventMatch::mae_s() const {
  double s = 0;
  for (double e : errors_s)
    s += std::abs(e);
  return errors_s.empty() ? NAN : s / static_cast<double>(errors_s.size());
}

double EventMatch::mean_s() const {
  double s = 0;
  for (double e : errors_s)
    s += e;
  return errors_s.empty() ? NAN : s / static_cast<double>(errors_s.size());
}

EventMatch match_events(const std::vector<GaitEvent>& truth, const std::vector<GaitEvent>& found,
                        double tolerance_s, double from_s, double to_s) {
  EventMatch m;
  std::vector<bool> used(found.size(), false);
  for (const GaitEvent& t : truth) {
    if (t.time_s < from_s || t.time_s > to_s) continue;
    int best = -1;
    for (std::size_t i = 0; i < found.size(); ++i) {
      const GaitEvent& f = found[i];
      if (used[i] || f.side != t.side || f.type != t.type) continue;
      if (std::abs(f.time_s - t.time_s) > tolerance_s) continue;
      if (best < 0 || std::abs(f.time_s - t.time_s) <
                          std::abs(found[static_cast<std::size_t>(best)].time_s - t.time_s))
        best = static_cast<int>(i);
    }
    if (best < 0) {
      ++m.missed;
      continue;
    }
    used[static_cast<std::size_t>(best)] = true;
    m.errors_s.push_back(found[static_cast<std::size_t>(best)].time_s - t.time_s);
  }
  for (std::size_t i = 0; i < found.size(); ++i)
    if (!used[i] && found[i].time_s >= from_s + tolerance_s &&
        found[i].time_s <= to_s - tolerance_s)
      ++m.false_events;
  return m;
}

}  // namespace stridecam::testing
