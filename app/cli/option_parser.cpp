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

namespace {

// Advances past the digits at text[i]; returns how many there were.
std::size_t skip_digits(std::string_view text, std::size_t& i) {
  const std::size_t start = i;
  while (i < text.size() && text[i] >= '0' && text[i] <= '9')
    ++i;
  return i - start;
}

void skip_sign(std::string_view text, std::size_t& i) {
  if (i < text.size() && (text[i] == '+' || text[i] == '-')) ++i;
}

// [+-]digits[.digits][e[+-]digits], digits on at least one side of the point.
bool is_decimal(std::string_view text) {
  std::size_t i = 0;
  skip_sign(text, i);
  std::size_t mantissa_digits = skip_digits(text, i);
  if (i < text.size() && text[i] == '.') {
    ++i;
    mantissa_digits += skip_digits(text, i);
  }
  if (mantissa_digits == 0) return false;
  if (i < text.size() && (text[i] == 'e' || text[i] == 'E')) {
    ++i;
    skip_sign(text, i);
    if (skip_digits(text, i) == 0) return false;
  }
  return i == text.size();
}

bool is_whole(std::string_view text) {
  std::size_t i = 0;
  skip_sign(text, i);
  return skip_digits(text, i) > 0 && i == text.size();
}

Status not_a_number(std::string_view option, std::string_view kind, const std::string& text,
                    std::string_view unit) {
  return Status::error(StatusCode::kInvalidArgument, "option '--%.*s' needs %.*s of %.*s, not '%s'",
                       static_cast<int>(option.size()), option.data(),
                       static_cast<int>(kind.size()), kind.data(), static_cast<int>(unit.size()),
                       unit.data(), text.c_str());
}

}  // namespace

Result<double> parse_number(std::string_view option, const std::string& text, double min,
                            double max, std::string_view unit) {
  if (!is_decimal(text)) return not_a_number(option, "a decimal number", text, unit);
  errno = 0;
  const double v = std::strtod(text.c_str(), nullptr);
  if (errno != 0 || !std::isfinite(v)) return not_a_number(option, "a decimal number", text, unit);
  if (v < min || v > max) {
    return Status::error(StatusCode::kInvalidArgument,
                         "option '--%.*s' must be between %g and %g %.*s, not %g",
                         static_cast<int>(option.size()), option.data(), min, max,
                         static_cast<int>(unit.size()), unit.data(), v);
  }
  return v;
}

Result<long long> parse_integer(std::string_view option, const std::string& text, long long min,
                                long long max, std::string_view unit) {
  if (!is_whole(text)) return not_a_number(option, "a whole number", text, unit);
  errno = 0;
  const long long v = std::strtoll(text.c_str(), nullptr, 10);
  if (errno != 0 || v < min || v > max) {
    return Status::error(StatusCode::kInvalidArgument,
                         "option '--%.*s' must be between %lld and %lld %.*s, not %s",
                         static_cast<int>(option.size()), option.data(), min, max,
                         static_cast<int>(unit.size()), unit.data(), text.c_str());
  }
  return v;
}

}  // namespace stridecam::cli
