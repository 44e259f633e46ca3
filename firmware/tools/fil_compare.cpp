// fil_compare: step-for-step comparison of two flight-loop logs (host stub and emulated
// target). Both print "row <k> <x0..x5> <u0..u2>" with exact float bit patterns.
//
//   fil_compare HOST.log TARGET.log --exact          every x and u bit-identical
//   fil_compare HOST.log TARGET.log --tolerance TOL  every |x_host - x_target| <= TOL [rad, rad/s]
//
// Exit 0 if the logs agree (same rows, same k), 1 if not, 2 on bad usage or unreadable logs.
#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <iomanip>
#include <iostream>
#include <sstream>
#include <string>
#include <vector>

namespace {

struct Row {
    unsigned long k;
    uint32_t bits[9];
};

float from_bits(uint32_t b) {
    float v = 0;
    std::memcpy(&v, &b, sizeof v);
    return v;
}

bool read_rows(const char *path, std::vector<Row> &rows) {
    std::ifstream in(path);
    if (!in) return false;
    std::string line;
    while (std::getline(in, line)) {
        if (line.rfind("row ", 0) != 0) continue;
        std::istringstream ss(line.substr(4));
        Row r{};
        ss >> r.k;
        for (uint32_t &b : r.bits) {
            std::string hex;
            ss >> hex;
            b = static_cast<uint32_t>(std::strtoul(hex.c_str(), nullptr, 16));
        }
        if (!ss) return false;
        rows.push_back(r);
    }
    return true;
}

/// What the command line asks for: bit identity, or a tolerance on x.
struct Criterion {
    bool exact = false;
    double tolerance = 0.0;  ///< [rad, rad/s] with exact false
};

/// false on a bad command line.
bool parse_criterion(int argc, char **argv, Criterion &c) {
    if (argc < 4) return false;
    const std::string mode = argv[3];
    if (mode == "--exact") {
        c.exact = true;
        return true;
    }
    if (mode != "--tolerance" || argc < 5) return false;
    char *end = nullptr;
    c.tolerance = std::strtod(argv[4], &end);
    return end != argv[4] && *end == '\0' && c.tolerance > 0;
}

/// The comparison of two logs of equal length, row by row.
struct Comparison {
    double worst_x = 0, worst_u = 0;
    std::size_t identical = 0;
    std::size_t first_bad;     ///< rows.size() when every row passes
    std::size_t k_mismatch;    ///< the first row whose k differs; rows.size() if none
};

Comparison compare(const std::vector<Row> &host, const std::vector<Row> &target, const Criterion &c) {
    Comparison r{0, 0, 0, host.size(), host.size()};
    for (std::size_t i = 0; i < host.size(); ++i) {
        if (host[i].k != target[i].k) {
            r.k_mismatch = i;
            return r;
        }
        bool same = true;
        for (int j = 0; j < 9; ++j) {
            same &= host[i].bits[j] == target[i].bits[j];
            const double d = std::fabs(static_cast<double>(from_bits(host[i].bits[j])) -
                                       static_cast<double>(from_bits(target[i].bits[j])));
            double &worst = j < 6 ? r.worst_x : r.worst_u;
            worst = std::fmax(worst, d);
        }
        r.identical += same ? 1 : 0;
        const bool ok = c.exact ? same : r.worst_x <= c.tolerance;
        if (!ok && r.first_bad == host.size()) r.first_bad = i;
    }
    return r;
}

}  // namespace

int main(int argc, char **argv) {
    Criterion criterion;
    if (!parse_criterion(argc, argv, criterion)) {
        std::cerr << "usage: fil_compare HOST.log TARGET.log --exact | --tolerance TOL (TOL > 0)\n";
        return 2;
    }
    std::vector<Row> host, target;
    if (!read_rows(argv[1], host) || !read_rows(argv[2], target)) {
        std::cerr << "fil_compare: cannot read the row lines of " << argv[1] << " or " << argv[2] << "\n";
        return 2;
    }
    if (host.empty() || host.size() != target.size()) {
        std::cout << "fil_compare: " << host.size() << " host rows, " << target.size() << " target rows\n";
        return 1;
    }
    const Comparison r = compare(host, target, criterion);
    if (r.k_mismatch != host.size()) {
        std::cout << "fil_compare: row " << r.k_mismatch << " is k=" << host[r.k_mismatch].k << " on the host, k="
                  << target[r.k_mismatch].k << " on the target\n";
        return 1;
    }
    std::cout << std::setprecision(3) << "fil_compare: " << host.size() << " rows, " << r.identical
              << " bit-identical, max |dx| " << r.worst_x << ", max |du| " << r.worst_u << " ("
              << (criterion.exact ? "exact required" : "tolerance on x") << ")\n";
    if (r.first_bad != host.size()) {
        std::cout << "fil_compare: FAILED from row k=" << host[r.first_bad].k << "\n";
        return 1;
    }
    return 0;
}
