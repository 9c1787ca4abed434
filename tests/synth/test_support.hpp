// Helpers shared by the synth tests: data presence (exit 77 = skip), file
// reading, tiny CSV/JSON probes.
#pragma once

#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "tests/synth/generator.hpp"

namespace stridecam::synth::testing {

inline std::filesystem::path data_dir() {
  return std::filesystem::path(STRIDECAM_SHARED_DIR) / "data" / "fukuchi-rbds001";
}

// libcamera habit: a test whose data is missing is skipped, not failed.
inline void require_data() {
  if (!std::filesystem::exists(data_dir() / "RBDS001runT35_markers.csv")) {
    std::fprintf(stderr, "skipping: the Fukuchi trial is not in %s\n", data_dir().c_str());
    std::exit(77);
  }
}

inline std::filesystem::path tmp_dir(const std::string& name) {
  const std::filesystem::path d = std::filesystem::path(STRIDECAM_TEST_TMP_DIR) / "synth" / name;
  std::filesystem::remove_all(d);
  std::filesystem::create_directories(d);
  return d;
}

inline std::string slurp(const std::filesystem::path& f) {
  std::ifstream in(f, std::ios::binary);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

// Rows of a CSV without its header; empty fields become NaN.
inline std::vector<std::vector<std::string>> csv_rows(const std::filesystem::path& f,
                                                      std::string* header = nullptr) {
  std::ifstream in(f);
  std::string line;
  std::vector<std::vector<std::string>> rows;
  if (std::getline(in, line) && header) *header = line;
  while (std::getline(in, line)) {
    std::vector<std::string> cells;
    std::stringstream ss(line);
    std::string c;
    while (std::getline(ss, c, ','))
      cells.push_back(c);
    if (!line.empty() && line.back() == ',') cells.push_back("");
    rows.push_back(cells);
  }
  return rows;
}

// The number after "key": in a flat JSON text.
inline double json_number(const std::string& json, const std::string& key) {
  const std::size_t k = json.find("\"" + key + "\":");
  if (k == std::string::npos) return std::nan("");
  return std::strtod(json.c_str() + k + key.size() + 3, nullptr);
}

}  // namespace stridecam::synth::testing
