// A whole number typed by a user or written by a tool, read strictly: decimal, nothing
// before or after it (strtoll alone would skip leading white space and stop at junk).
#pragma once

#include <cctype>
#include <cerrno>
#include <cstdlib>
#include <string>

namespace dpc::sim {

/// True, with v, when s is a whole decimal number in [lo, hi] and nothing else.
inline bool parse_whole_number(const std::string &s, long long lo, long long hi, long long &v) {
    if (s.empty() || std::isspace(static_cast<unsigned char>(s.front()))) return false;
    char *end = nullptr;
    errno = 0;
    v = std::strtoll(s.c_str(), &end, 10);
    return errno == 0 && end == s.c_str() + s.size() && v >= lo && v <= hi;
}

}  // namespace dpc::sim
