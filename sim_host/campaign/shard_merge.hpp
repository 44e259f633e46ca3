// Reading a campaign's runs.csv back and merging the shards of one campaign. A shard is
// refused, naming its file and line, unless it is exactly what dpc_campaign writes: the
// campaign line, the columns in their order, then whole runs in increasing order (each
// once, its modes in the campaign line's order), the draws those of the campaign's seed,
// the last line complete. The shards of a merge must be of one campaign and hold every run
// exactly once. Host only.
#pragma once

#include <string>
#include <vector>

#include "campaign.hpp"

namespace dpc::sim {

/// One runs.csv as read back.
struct RunsShard {
    std::string path;
    std::string header;  ///< the campaign line (line 1)
    CampaignSpec spec;   ///< the campaign it names; its base study is the paper's with the line's steps
    std::vector<RunRecord> records;
};

/// The line of runs.csv on which record `row` (0-based) of a shard stands.
long runs_csv_line(size_t row);

/// The campaign that a runs.csv's first line names: "" on success, else what is wrong.
std::string campaign_from_runs_csv_header(const std::string &header, CampaignSpec &spec);

/// Reads and checks one runs.csv: "" on success, else "<path>:<line>: <what is wrong>" (or
/// "cannot read '<path>' (<reason>)"). `shard` is written only on success.
std::string read_runs_csv(const std::string &path, RunsShard &shard);

/// The whole campaign from its shards, in any order: "" on success, else the message naming
/// the file and line at fault. `spec` and `records` are written only on success.
std::string merge_shards(const std::vector<RunsShard> &shards, CampaignSpec &spec, std::vector<RunRecord> &records);

}  // namespace dpc::sim
