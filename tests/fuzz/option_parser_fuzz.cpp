// Fuzz target: the sub-commands' option parser (argv is outside input too:
// scripts pass file names and numbers through it). The input's lines are the
// arguments after the sub-command's name. Invariants: no crash; every parsed
// option is one of the specs, and a number that parses is finite and within
// its bounds.
#include <cmath>
#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

#include "app/cli/option_parser.hpp"
#include "tests/fuzz/fuzz_check.hpp"

using stridecam::fuzz::require;

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  static const std::vector<stridecam::cli::OptionSpec> kSpecs = {
      {"format", true},    {"baud", true},    {"fps", true}, {"as-fast-as-possible", false},
      {"idle-exit", true}, {"verbose", false}};
  std::vector<std::string> args{"fuzz"};
  std::string current;
  for (std::size_t i = 0; i < size; ++i) {
    if (data[i] == '\n') {
      args.push_back(current);
      current.clear();
    } else {
      current.push_back(static_cast<char>(data[i]));
    }
  }
  if (!current.empty()) args.push_back(current);
  std::vector<char*> argv;
  for (std::string& a : args)
    argv.push_back(a.data());
  argv.push_back(nullptr);
  auto parsed = stridecam::cli::parse_options(static_cast<int>(args.size()), argv.data(), kSpecs);
  if (!parsed) return 0;
  for (const auto& [name, value] : parsed->values) {
    bool known = false;
    for (const auto& spec : kSpecs)
      known = known || spec.name == name;
    require(known);
    auto number = stridecam::cli::parse_number(name, value, -1e6, 1e6, "units");
    if (number) require(std::isfinite(number.value()) && std::abs(number.value()) <= 1e6);
    auto whole = stridecam::cli::parse_integer(name, value, -1'000'000, 1'000'000, "units");
    if (whole) require(whole.value() >= -1'000'000 && whole.value() <= 1'000'000);
  }
  return 0;
}
