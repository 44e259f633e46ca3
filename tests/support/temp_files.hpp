// Scratch files of the tests: a fresh, empty directory under the system's temporary one,
// and a file's whole text written or read as bytes.
#pragma once

#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

namespace dpc::test {

/// <temp>/dpc_<name>, emptied: each test names its own.
inline std::filesystem::path fresh_temp_dir(const std::string &name) {
    const std::filesystem::path dir = std::filesystem::temp_directory_path() / ("dpc_" + name);
    std::filesystem::remove_all(dir);
    std::filesystem::create_directories(dir);
    return dir;
}

inline void write_text(const std::filesystem::path &p, const std::string &text) {
    std::ofstream out(p, std::ios::binary);
    out << text;
}

inline std::string read_text(const std::filesystem::path &p) {
    std::ifstream in(p, std::ios::binary);
    std::ostringstream s;
    s << in.rdbuf();
    return s.str();
}

}  // namespace dpc::test
