// A numeric CSV table of a study (a reference x_d(k) or a disturbance d(k), one row per
// sample k = 0, 1, ...): a header line naming the columns, then rows of numbers. Strict:
// every row has exactly the header's number of fields, each a finite number. Host only.
#pragma once

#include <string>
#include <vector>

namespace dpc::sim {

struct CsvTable {
    std::vector<double> values;  ///< row-major, rows x columns
    size_t columns = 0;
    long rows = 0;
};

/// Reads `path`, whose header must be one of `headers` (exact column names, in order).
/// Returns "" on success; else "<path>:<line>: <what was expected>", or "cannot read
/// '<path>' (<reason>)" when the file cannot be opened. `out` is written only on success.
std::string read_csv_table(const std::string &path, const std::vector<std::vector<std::string>> &headers,
                           CsvTable &out);

}  // namespace dpc::sim
