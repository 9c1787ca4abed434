// Command-line options for the sub-commands: `--name value`, `--name=value`,
// boolean `--flag`, and positional arguments. Start-up code: allocation is fine.
#pragma once

#include <map>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "algo/core/status.hpp"

namespace stridecam::cli {

struct OptionSpec {
  std::string_view name;  // without the leading "--"
  bool takes_value;
};

struct ParsedOptions {
  std::map<std::string, std::string, std::less<>> values;  // flags map to ""
  std::vector<std::string> positional;

  bool has(std::string_view name) const { return values.find(name) != values.end(); }
  std::optional<std::string> get(std::string_view name) const;
};

// argv[0] is the sub-command's name, used in messages.
Result<ParsedOptions> parse_options(int argc, char** argv, const std::vector<OptionSpec>& specs);

// A number as a user types it: decimal digits with an optional sign, point
// and exponent; no hex, no inf or nan, no spaces. Refused with one sentence
// naming the option and the unit (a noun: "seconds", "frames per second").
Result<double> parse_number(std::string_view option, const std::string& text, double min,
                            double max, std::string_view unit);

// The same for a whole number (digits and an optional sign only).
Result<long long> parse_integer(std::string_view option, const std::string& text, long long min,
                                long long max, std::string_view unit);

}  // namespace stridecam::cli
