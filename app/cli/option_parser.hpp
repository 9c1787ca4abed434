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

// Parses a finite number within [min, max]; the message names the option.
Result<double> parse_number(std::string_view option, const std::string& text, double min,
                            double max);

}  // namespace stridecam::cli
