#include "csv_table.hpp"

#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <cstring>
#include <fstream>

namespace dpc::sim {

namespace {

std::vector<std::string> split_fields(const std::string &line) {
    std::vector<std::string> fields;
    size_t start = 0;
    for (;;) {
        const size_t comma = line.find(',', start);
        std::string f = line.substr(start, comma == std::string::npos ? std::string::npos : comma - start);
        const size_t a = f.find_first_not_of(" \t"), b = f.find_last_not_of(" \t");
        fields.push_back(a == std::string::npos ? "" : f.substr(a, b - a + 1));
        if (comma == std::string::npos) return fields;
        start = comma + 1;
    }
}

std::string header_text(const std::vector<std::string> &names) {
    std::string s;
    for (const std::string &n : names) s += (s.empty() ? "" : ",") + n;
    return s;
}

bool parse_number(const std::string &s, double &v) {
    if (s.empty()) return false;
    char *end = nullptr;
    errno = 0;
    v = std::strtod(s.c_str(), &end);
    return errno == 0 && end == s.c_str() + s.size() && std::isfinite(v);
}

}  // namespace

std::string read_csv_table(const std::string &path, const std::vector<std::vector<std::string>> &headers,
                           CsvTable &out) {
    std::ifstream in(path);
    if (!in) return "cannot read '" + path + "' (" + std::strerror(errno) + ")";
    std::string line;
    long line_no = 0;
    auto at = [&](const std::string &what) { return path + ":" + std::to_string(line_no) + ": " + what; };
    auto strip_cr = [](std::string &l) {
        if (!l.empty() && l.back() == '\r') l.pop_back();
    };
    if (!std::getline(in, line)) return path + ":1: expected a header line, the file is empty";
    ++line_no;
    strip_cr(line);
    const std::vector<std::string> header = split_fields(line);
    const std::vector<std::string> *match = nullptr;
    for (const auto &h : headers)
        if (h == header) match = &h;
    if (match == nullptr) {
        std::string expected;
        for (const auto &h : headers) expected += (expected.empty() ? "" : " or ") + std::string("'") + header_text(h) + "'";
        return at("expected the header " + expected + ", got '" + line + "'");
    }
    CsvTable t;
    t.columns = match->size();
    while (std::getline(in, line)) {
        ++line_no;
        strip_cr(line);
        if (line.find_first_not_of(" \t") == std::string::npos) continue;  // blank lines (a trailing one, say)
        const std::vector<std::string> fields = split_fields(line);
        if (fields.size() != t.columns)
            return at("expected " + std::to_string(t.columns) + " numbers (" + header_text(*match) + "), got " +
                      std::to_string(fields.size()) + " fields");
        for (size_t c = 0; c < fields.size(); ++c) {
            double v = 0;
            if (!parse_number(fields[c], v))
                return at("column " + (*match)[c] + ": expected a finite number, got '" + fields[c] + "'");
            t.values.push_back(v);
        }
        ++t.rows;
    }
    if (in.bad()) return "cannot read '" + path + "' (read error)";
    if (t.rows == 0) return at("expected at least one row of numbers after the header");
    out = std::move(t);
    return "";
}

}  // namespace dpc::sim
