#include "app/cli/option_parser.hpp"

#include <cerrno>
#include <cmath>
#include <cstdlib>

namespace stridecam::cli {

std::optional<std::string> ParsedOptions::get(std::string_view name) const {
  const auto it = values.find(name);
  if (it == values.end()) return std::nullopt;
  return it->second;
}

Result<ParsedOptions> parse_options(int argc, char** argv, const std::vector<OptionSpec>& specs) {
  const char* command = argc > 0 ? argv[0] : "stridecam";
  ParsedOptions out;
  bool only_positional = false;
  for (int i = 1; i < argc; ++i) {
    std::string_view arg = argv[i];
    if (only_positional || arg.size() < 2 || arg.substr(0, 2) != "--") {
      if (!only_positional && arg.size() > 1 && arg[0] == '-') {
        return Status::error(StatusCode::kInvalidArgument,
                             "unknown option '%s' (see 'stridecam %s --help')", argv[i], command);
      }
      out.positional.emplace_back(arg);
      continue;
    }
    if (arg == "--") {
      only_positional = true;
      continue;
    }
    std::string_view name = arg.substr(2);
    std::optional<std::string_view> inline_value;
    if (const auto eq = name.find('='); eq != std::string_view::npos) {
      inline_value = name.substr(eq + 1);
      name = name.substr(0, eq);
    }
    const OptionSpec* spec = nullptr;
    for (const auto& s : specs)
      if (s.name == name) spec = &s;
    if (spec == nullptr) {
      return Status::error(StatusCode::kInvalidArgument,
                           "unknown option '--%.*s' (see 'stridecam %s --help')",
                           static_cast<int>(name.size()), name.data(), command);
    }
    std::string value;
    if (spec->takes_value) {
      if (inline_value) {
        value = *inline_value;
      } else if (i + 1 < argc) {
        value = argv[++i];
      } else {
        return Status::error(StatusCode::kInvalidArgument, "option '--%.*s' needs a value",
                             static_cast<int>(name.size()), name.data());
      }
    } else if (inline_value) {
      return Status::error(StatusCode::kInvalidArgument, "option '--%.*s' takes no value",
                           static_cast<int>(name.size()), name.data());
    }
    if (out.values.count(name)) {
      return Status::error(StatusCode::kInvalidArgument, "option '--%.*s' is given twice",
                           static_cast<int>(name.size()), name.data());
    }
    out.values.emplace(std::string(name), std::move(value));
  }
  return out;
}

Result<double> parse_number(std::string_view option, const std::string& text, double min,
                            double max) {
  errno = 0;
  char* end = nullptr;
  const double v = std::strtod(text.c_str(), &end);
  if (text.empty() || end != text.c_str() + text.size() || errno != 0 || !std::isfinite(v)) {
    return Status::error(StatusCode::kInvalidArgument, "option '--%.*s' needs a number, not '%s'",
                         static_cast<int>(option.size()), option.data(), text.c_str());
  }
  if (v < min || v > max) {
    return Status::error(StatusCode::kInvalidArgument,
                         "option '--%.*s' must be between %g and %g, not %g",
                         static_cast<int>(option.size()), option.data(), min, max, v);
  }
  return v;
}

}  // namespace stridecam::cli
