// A Monte Carlo campaign: N closed loops of a study, each on a plant drawn around the
// study's own (inertias, S and gamma within +-20 %, mass and true delay uniform over the
// robustness envelope, sim/robustness_envelope.hpp) with measurement noise, every
// controller mode flown on the same draws. Run i's numbers come from its own substreams of the campaign seed
// (measurement_noise.hpp), so a run is the same whatever thread, order or shard runs it.
// Host only.
#pragma once

#include <array>
#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include "dpc/mode.hpp"
#include "sim/evaluation.hpp"
#include "sim/mode_names.hpp"
#include "sim/robustness_envelope.hpp"
#include "simulation.hpp"
#include "study_file.hpp"

namespace dpc::sim {

/// What a campaign draws and how it runs. The defaults are the campaign dpc_campaign runs
/// unless told otherwise: every mode, the robustness envelope, 1000 runs.
struct CampaignSpec {
    LoadedStudy base;                       ///< the study each run perturbs (controller, reference, ...)
    long runs = 1000;                       ///< N
    std::uint64_t seed = 1;                 ///< the campaign seed
    std::vector<Mode> modes = all_modes();
    double inertia_spread = 0.2;            ///< [-] Ixx, Iyy, Izz, Ixz each times U(1 - s, 1 + s)
    double rotor_spread = 0.2;              ///< [-] S_beta and gamma_beta each times U(1 - s, 1 + s)
    double mass_min_kg = RobustnessEnvelope::mass_min_kg;  ///< [kg] uniform
    double mass_max_kg = RobustnessEnvelope::mass_max_kg;  ///< [kg]
    int delay_error_max = RobustnessEnvelope::delay_error_max;  ///< [samples] true delay h + U{-e..+e}
    double noise_angle_rad = 0.1 * kRadPerDeg;    ///< 0.1 deg
    double noise_rate_rad_s = 0.5 * kRadPerDeg;   ///< 0.5 deg/s
    double bound_rad = kBoundedAngleDeg * kRadPerDeg;  ///< a run is bounded while every angle stays below
    Precision precision = Precision::Float;
    std::string study_id;                   ///< names the base study in runs.csv (study_fingerprint)
};

/// A short fingerprint of a study (FNV-1a of its study file text), so that shards of
/// campaigns on different studies cannot be merged.
std::string study_fingerprint(const LoadedStudy &study);

/// The draws of one run (the same for every mode).
struct RunDraw {
    long index = 0;
    double Ixx_factor = 1, Iyy_factor = 1, Izz_factor = 1, Ixz_factor = 1;
    double S_factor = 1, gamma_factor = 1;
    double mass_kg = 10;
    int delay_error = 0;  ///< [samples] true delay - h
    std::uint64_t noise_seed = 0;
};

/// One run of one mode.
struct RunRecord {
    RunDraw draw;
    Mode mode = Mode::Proposed;
    bool bounded = false;                 ///< every angle stayed below the bound
    std::array<double, 3> last60_rms_deg{};  ///< RMS tracking error over the evaluation window per axis (inf if unbounded)
};

/// The draws of run i of the campaign (a pure function of the seed and i).
RunDraw draw_run(const CampaignSpec &spec, long index);

/// The base study with run i's plant and noise.
Study<double> study_of_run(const CampaignSpec &spec, const RunDraw &draw);

/// Flies run i in `mode`.
RunRecord fly(const CampaignSpec &spec, const RunDraw &draw, Mode mode);

/// Called after each run, from the worker that flew it: runs done so far, and of how many.
using CampaignProgress = std::function<void(long done, long total)>;

/// The runs [first, last) of slice `shard` of `shards` (0 <= shard < shards) of a campaign of
/// `runs`: [shard runs / shards, (shard + 1) runs / shards), so that the slices cover every run once.
struct ShardRuns {
    long first, last;
};
inline ShardRuns shard_runs(long runs, long shard, long shards) {
    return {runs * shard / shards, runs * (shard + 1) / shards};
}

/// Runs [first, last) of the campaign in every mode, on `threads` threads (0: every core),
/// ordered by run index then mode. The same records whatever the thread count.
std::vector<RunRecord> run_campaign(const CampaignSpec &spec, long first, long last, unsigned threads,
                                    const CampaignProgress &progress = {});

/// Per mode: the bounded fraction, its split by delay error, and the median and 95th
/// percentile of the evaluation window's RMS per axis (an unbounded run counts as infinite).
struct ModeSummary {
    Mode mode = Mode::Proposed;
    long runs = 0;
    double bounded_fraction = 0;
    std::array<double, 3> median_deg{}, p95_deg{};
    std::vector<int> delay_errors;          ///< -e .. +e
    std::vector<double> bounded_by_delay;   ///< bounded fraction at each delay error
    std::vector<long> runs_by_delay;
};
std::vector<ModeSummary> summarize(const CampaignSpec &spec, const std::vector<RunRecord> &records);

/// runs.csv: one row per run and mode, round-trip exact (%.17g), with a header naming the
/// campaign (seed, runs, draws) so that shards can be checked against each other.
/// It is read back by shard_merge.hpp.
std::string runs_csv_header(const CampaignSpec &spec);
extern const char *const kRunsCsvColumns;  ///< runs.csv's second line
bool write_runs_csv(const CampaignSpec &spec, const std::vector<RunRecord> &records, const std::string &path);

/// campaign.md, campaign.csv and campaign.json from the records (the same bytes for the
/// same records, however they were produced).
bool write_campaign_tables(const CampaignSpec &spec, const std::vector<ModeSummary> &summary,
                           const std::string &dir);

}  // namespace dpc::sim
