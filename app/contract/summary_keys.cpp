#include "app/contract/summary_keys.hpp"

#include <cmath>
#include <cstdio>

namespace stridecam::contract {

void append_json_number(std::string& out, const JsonNumberKey& key, double value) {
  out += '"';
  out += key.name;
  out += "\": ";
  if (!std::isfinite(value)) {
    out += "null";
    return;
  }
  char buf[512];  // %f of the largest double: 309 digits and the decimals
  const int n = std::snprintf(buf, sizeof buf, "%.*f", key.decimals, value);
  out.append(buf, static_cast<std::size_t>(n));
}

}  // namespace stridecam::contract
