// What a run leaves on disk: trajectory.csv (every sample, round-trip exact), summary.json
// (tracking metrics in degrees), and the comparison table of several runs.
#pragma once

#include <array>
#include <string>
#include <vector>

#include "simulation.hpp"

namespace dpc::sim {

/// Attitude tracking error x(k) - x_d(k), per axis, in degrees.
struct TrackingMetrics {
    long samples = 0;
    std::array<double, 3> rms_deg{}, max_deg{};
};

struct RunMetrics {
    TrackingMetrics whole;  ///< all recorded samples
    TrackingMetrics last;   ///< the evaluation window of the requested run (evaluation.hpp)
    bool diverged = false;  ///< stopped early, or some |error| past the divergence limit (evaluation.hpp)
};

RunMetrics compute_metrics(const SimResult &r);

/// Exactly: k,t,phi,theta,psi,p,q,r,phi_d,...,r_d,u1,u2,u3,d1,d2,d3,dhat1..3,dpred1..3
extern const char *const kTrajectoryHeader;

bool write_trajectory_csv(const SimResult &r, const std::string &path);

/// prediction.csv: k,t,chi1..chi6,xp1..xp6, the controller's two predictions of x(k+h).
extern const char *const kPredictionHeader;
bool write_prediction_csv(const SimResult &r, const std::string &path);
bool write_summary_json(const SimResult &r, const RunMetrics &m, const std::string &path);

struct ComparisonEntry {
    std::string controller;
    RunMetrics metrics;
};
bool write_comparison(const std::vector<ComparisonEntry> &entries, const std::string &markdown_path,
                      const std::string &csv_path);

/// A double as JSON: %.17g, or null when not finite.
std::string json_number(double v);

}  // namespace dpc::sim
