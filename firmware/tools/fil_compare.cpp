// fil_compare: step-for-step comparison of two flight-loop logs (host stub and emulated
// target). Both print "row <k> <x0..x5> <u0..u2>" with exact float bit patterns.
//
//   fil_compare HOST.log TARGET.log --exact          every x and u bit-identical
//   fil_compare HOST.log TARGET.log --tolerance TOL  every |x_host - x_target| <= TOL [rad, rad/s]
//
// Exit 0 if the logs agree (same rows, same k), 1 if not, 2 on bad usage or unreadable logs.
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

namespace {

struct Row {
    unsigned long k;
    uint32_t bits[9];
};

float from_bits(uint32_t b) {
    float v;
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

}  // namespace

int main(int argc, char **argv) {
    if (argc < 4) {
        std::fprintf(stderr, "usage: fil_compare HOST.log TARGET.log --exact | --tolerance TOL\n");
        return 2;
    }
    const bool exact = std::strcmp(argv[3], "--exact") == 0;
    const double tolerance = (!exact && argc >= 5) ? std::atof(argv[4]) : 0.0;
    if (!exact && (std::strcmp(argv[3], "--tolerance") != 0 || argc < 5 || !(tolerance > 0))) {
        std::fprintf(stderr, "fil_compare: need --exact or --tolerance TOL > 0\n");
        return 2;
    }
    std::vector<Row> host, target;
    if (!read_rows(argv[1], host) || !read_rows(argv[2], target)) {
        std::fprintf(stderr, "fil_compare: cannot read the row lines of %s or %s\n", argv[1], argv[2]);
        return 2;
    }
    if (host.empty() || host.size() != target.size()) {
        std::printf("fil_compare: %zu host rows, %zu target rows\n", host.size(), target.size());
        return 1;
    }
    double worst_x = 0, worst_u = 0;
    size_t identical = 0, first_bad = host.size();
    for (size_t i = 0; i < host.size(); ++i) {
        if (host[i].k != target[i].k) {
            std::printf("fil_compare: row %zu is k=%lu on the host, k=%lu on the target\n", i, host[i].k, target[i].k);
            return 1;
        }
        bool same = true;
        for (int j = 0; j < 9; ++j) {
            same &= host[i].bits[j] == target[i].bits[j];
            const double d = std::fabs(static_cast<double>(from_bits(host[i].bits[j])) -
                                       static_cast<double>(from_bits(target[i].bits[j])));
            (j < 6 ? worst_x : worst_u) = std::fmax(j < 6 ? worst_x : worst_u, d);
        }
        identical += same ? 1 : 0;
        const bool ok = exact ? same : worst_x <= tolerance;
        if (!ok && first_bad == host.size()) first_bad = i;
    }
    std::printf("fil_compare: %zu rows, %zu bit-identical, max |dx| %.3g, max |du| %.3g (%s)\n", host.size(), identical,
                worst_x, worst_u, exact ? "exact required" : "tolerance on x");
    if (first_bad != host.size()) {
        std::printf("fil_compare: FAILED from row k=%lu\n", host[first_bad].k);
        return 1;
    }
    return 0;
}
