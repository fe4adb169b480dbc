// CSV text shared by signals.csv and the sweep's results.csv: numbers as the shortest round-trip
// text (so equal values give byte-identical files), fields quoted per RFC 4180 when needed.
#pragma once

#include <charconv>
#include <string>

namespace superblock::detail {

inline void appendNumber(std::string& out, double v) {
  char buf[32];
  const auto res = std::to_chars(buf, buf + sizeof buf, v);
  out.append(buf, res.ptr);
}

inline void appendField(std::string& out, const std::string& f) {
  if (f.find_first_of(",\"\r\n") == std::string::npos) {
    out += f;
    return;
  }
  out += '"';
  for (char c : f) {
    if (c == '"') out += '"';
    out += c;
  }
  out += '"';
}

}  // namespace superblock::detail
