#include "campaign.hpp"

#include <algorithm>
#include <atomic>
#include <cmath>
#include <cstdio>
#include <limits>
#include <nlohmann/json.hpp>
#include <sstream>

#include "parallel.hpp"
#include "sim/plant/measurement_noise.hpp"
#include "sim/study_controller.hpp"

namespace dpc::sim {

namespace {

constexpr std::uint64_t kDrawStream = 0, kNoiseStream = 1;

/// U(lo, hi) from one uniform in [0, 1): lo + (hi - lo) u, two roundings, the same everywhere.
DPC_SIM_NO_FP_CONTRACT_FN double uniform(NormalStream &s, double lo, double hi) {
    DPC_SIM_NO_FP_CONTRACT
    return lo + (hi - lo) * s.uniform01();
}

/// Nearest-rank percentile of sorted values (q in [0, 1]): the value at rank ceil(q n).
double percentile(const std::vector<double> &sorted, double q) {
    if (sorted.empty()) return std::numeric_limits<double>::quiet_NaN();
    long rank = static_cast<long>(std::ceil(q * static_cast<double>(sorted.size())));
    rank = std::clamp(rank, 1L, static_cast<long>(sorted.size()));
    return sorted[static_cast<size_t>(rank - 1)];
}

std::string number(double v) {
    if (std::isinf(v)) return v > 0 ? "inf" : "-inf";
    char buf[40];
    std::snprintf(buf, sizeof buf, "%.17g", v);
    return buf;
}

std::string table_number(double v) {
    if (std::isinf(v)) return "inf";
    if (std::isnan(v)) return "n/a";
    char buf[40];
    std::snprintf(buf, sizeof buf, v >= 1e4 ? "%.3g" : "%.4f", v);
    return buf;
}

/// A number as JSON: null when not finite (an unbounded run's infinite RMS, a delay error without runs).
nlohmann::ordered_json json_value(double v) { return std::isfinite(v) ? nlohmann::ordered_json(v) : nlohmann::ordered_json(nullptr); }

nlohmann::ordered_json json_values(const std::array<double, 3> &v) {
    return nlohmann::ordered_json::array({json_value(v[0]), json_value(v[1]), json_value(v[2])});
}

/// "-2", "+0", "+1": a delay error as the tables name it.
std::string signed_text(int v) {
    char buf[16];
    std::snprintf(buf, sizeof buf, "%+d", v);
    return buf;
}

}  // namespace

std::string study_fingerprint(const LoadedStudy &study) {
    std::uint64_t hash = 1469598103934665603ull;
    for (unsigned char c : study_to_json(study)) {
        hash ^= c;
        hash *= 1099511628211ull;
    }
    char buf[20];
    std::snprintf(buf, sizeof buf, "%016llx", static_cast<unsigned long long>(hash));
    return buf;
}

RunDraw draw_run(const CampaignSpec &spec, long index) {
    NormalStream s(substream_seed(spec.seed, static_cast<std::uint64_t>(index), kDrawStream));
    RunDraw d;
    d.index = index;
    const double a = spec.inertia_spread, b = spec.rotor_spread;
    d.Ixx_factor = uniform(s, 1 - a, 1 + a);
    d.Iyy_factor = uniform(s, 1 - a, 1 + a);
    d.Izz_factor = uniform(s, 1 - a, 1 + a);
    d.Ixz_factor = uniform(s, 1 - a, 1 + a);
    d.S_factor = uniform(s, 1 - b, 1 + b);
    d.gamma_factor = uniform(s, 1 - b, 1 + b);
    d.mass_kg = uniform(s, spec.mass_min_kg, spec.mass_max_kg);
    const int choices = 2 * spec.delay_error_max + 1;
    d.delay_error = static_cast<int>(std::min(std::floor(s.uniform01() * choices), choices - 1.0)) - spec.delay_error_max;
    d.noise_seed = substream_seed(spec.seed, static_cast<std::uint64_t>(index), kNoiseStream);
    return d;
}

Study<double> study_of_run(const CampaignSpec &spec, const RunDraw &d) {
    Study<double> s = spec.base.study;
    HeliParams<double> &p = s.plant.heli;
    p.Ixx *= d.Ixx_factor;
    p.Iyy *= d.Iyy_factor;
    p.Izz *= d.Izz_factor;
    p.Ixz *= d.Ixz_factor;
    p.S_beta *= d.S_factor;
    p.gamma_beta *= d.gamma_factor;
    p.mass = d.mass_kg;
    // the true delay, h + e samples; C_mr and l_T are not drawn, so the plant's trim M_d is
    // the controller's exactly and a yaw offset cannot hide an instability
    s.plant.delay_s = s.delay_s + d.delay_error * s.sample_period_s;
    s.measurement.noise_angle_rad = spec.noise_angle_rad;
    s.measurement.noise_rate_rad_s = spec.noise_rate_rad_s;
    s.measurement.noise_seed = d.noise_seed;
    return s;
}

RunRecord fly(const CampaignSpec &spec, const RunDraw &draw, Mode mode) {
    Study<double> s = study_of_run(spec, draw);
    s.controller.mode = mode;
    RunRecord rec;
    rec.draw = draw;
    rec.mode = mode;
    const long last_from = evaluation_window_start(s.steps);
    std::array<double, 3> sum_sq{};
    long last_samples = 0;
    bool bounded = true;
    const SimResult r = simulate(s, spec.precision, [&](const Sample &row) {
        for (size_t a = 0; a < 3; ++a) bounded &= std::fabs(row.x[a]) < spec.bound_rad;
        if (!bounded) return false;
        if (row.k >= last_from) {
            for (size_t a = 0; a < 3; ++a) {
                const double e = (row.x[a] - row.x_d[a]) * kDegPerRad;
                sum_sq[a] += e * e;
            }
            ++last_samples;
        }
        return true;
    });
    rec.bounded = bounded && ok(r.init_status) && r.stopped_at < 0 && last_samples > 0;
    for (size_t a = 0; a < 3; ++a)
        rec.last60_rms_deg[a] = rec.bounded ? std::sqrt(sum_sq[a] / static_cast<double>(last_samples)) : HUGE_VAL;
    return rec;
}

std::vector<RunRecord> run_campaign(const CampaignSpec &spec, long first, long last, unsigned threads,
                                    const CampaignProgress &progress) {
    const long runs = last > first ? last - first : 0;
    const size_t per_run = spec.modes.size();
    std::vector<RunRecord> records(static_cast<size_t>(runs) * per_run);
    std::atomic<long> done{0};
    // Each run writes its records to their fixed places: the result does not depend on the scheduling.
    parallel_for(static_cast<int>(runs), static_cast<int>(threads), [&](int i) {
        const RunDraw draw = draw_run(spec, first + i);
        for (size_t m = 0; m < per_run; ++m)
            records[static_cast<size_t>(i) * per_run + m] = fly(spec, draw, spec.modes[m]);
        const long finished = ++done;
        if (progress) progress(finished, runs);
    });
    return records;
}

std::vector<ModeSummary> summarize(const CampaignSpec &spec, const std::vector<RunRecord> &records) {
    std::vector<ModeSummary> out;
    for (Mode mode : spec.modes) {
        ModeSummary m;
        m.mode = mode;
        std::array<std::vector<double>, 3> rms;
        long bounded = 0;
        for (int e = -spec.delay_error_max; e <= spec.delay_error_max; ++e) m.delay_errors.push_back(e);
        std::vector<long> bounded_at(m.delay_errors.size(), 0);
        m.runs_by_delay.assign(m.delay_errors.size(), 0);
        for (const RunRecord &r : records) {
            if (r.mode != mode) continue;
            ++m.runs;
            bounded += r.bounded;
            for (size_t a = 0; a < 3; ++a) rms[a].push_back(r.last60_rms_deg[a]);
            const size_t slot = static_cast<size_t>(r.draw.delay_error + spec.delay_error_max);
            if (slot < m.delay_errors.size()) {
                ++m.runs_by_delay[slot];
                bounded_at[slot] += r.bounded;
            }
        }
        m.bounded_fraction = m.runs > 0 ? static_cast<double>(bounded) / static_cast<double>(m.runs) : 0.0;
        for (size_t a = 0; a < 3; ++a) {
            std::sort(rms[a].begin(), rms[a].end());
            m.median_deg[a] = percentile(rms[a], 0.5);
            m.p95_deg[a] = percentile(rms[a], 0.95);
        }
        for (size_t i = 0; i < m.delay_errors.size(); ++i)
            m.bounded_by_delay.push_back(m.runs_by_delay[i] > 0 ? static_cast<double>(bounded_at[i]) /
                                                                       static_cast<double>(m.runs_by_delay[i])
                                                                 : std::numeric_limits<double>::quiet_NaN());
        out.push_back(m);
    }
    return out;
}

const char *const kRunsCsvColumns =
    "run,mode,Ixx_factor,Iyy_factor,Izz_factor,Ixz_factor,S_factor,gamma_factor,mass_kg,delay_error,noise_seed,"
    "bounded,rms_phi_deg,rms_theta_deg,rms_psi_deg";

std::string runs_csv_header(const CampaignSpec &spec) {
    std::ostringstream h;
    h << "# dpc_campaign runs=" << spec.runs << " seed=" << spec.seed << " inertia_spread=" << number(spec.inertia_spread)
      << " rotor_spread=" << number(spec.rotor_spread) << " mass_kg=" << number(spec.mass_min_kg) << ".."
      << number(spec.mass_max_kg) << " delay_error_max=" << spec.delay_error_max
      << " noise_angle_rad=" << number(spec.noise_angle_rad) << " noise_rate_rad_s=" << number(spec.noise_rate_rad_s)
      << " study=" << spec.study_id << " steps=" << spec.base.study.steps
      << " precision=" << precision_name(spec.precision) << " modes=";
    for (size_t i = 0; i < spec.modes.size(); ++i) h << (i ? "," : "") << mode_name(spec.modes[i]);
    return h.str();
}

bool write_runs_csv(const CampaignSpec &spec, const std::vector<RunRecord> &records, const std::string &path) {
    std::FILE *f = std::fopen(path.c_str(), "w");
    if (f == nullptr) return false;
    std::fprintf(f, "%s\n", runs_csv_header(spec).c_str());
    std::fprintf(f, "%s\n", kRunsCsvColumns);
    for (const RunRecord &r : records) {
        const RunDraw &d = r.draw;
        std::fprintf(f, "%ld,%s,%s,%s,%s,%s,%s,%s,%s,%d,%llu,%d,%s,%s,%s\n", d.index, mode_name(r.mode),
                     number(d.Ixx_factor).c_str(), number(d.Iyy_factor).c_str(), number(d.Izz_factor).c_str(),
                     number(d.Ixz_factor).c_str(), number(d.S_factor).c_str(), number(d.gamma_factor).c_str(),
                     number(d.mass_kg).c_str(), d.delay_error, static_cast<unsigned long long>(d.noise_seed),
                     r.bounded ? 1 : 0, number(r.last60_rms_deg[0]).c_str(), number(r.last60_rms_deg[1]).c_str(),
                     number(r.last60_rms_deg[2]).c_str());
    }
    const bool good = std::ferror(f) == 0;
    return std::fclose(f) == 0 && good;
}

bool write_campaign_tables(const CampaignSpec &spec, const std::vector<ModeSummary> &summary, const std::string &dir) {
    const std::string md_path = dir + "/campaign.md", csv_path = dir + "/campaign.csv", json_path = dir + "/campaign.json";
    std::FILE *md = std::fopen(md_path.c_str(), "w");
    std::FILE *csv = std::fopen(csv_path.c_str(), "w");
    std::FILE *js = std::fopen(json_path.c_str(), "w");
    if (md == nullptr || csv == nullptr || js == nullptr) {
        for (std::FILE *f : {md, csv, js})
            if (f != nullptr) std::fclose(f);
        return false;
    }
    std::fprintf(md, "Monte Carlo campaign: %ld runs, seed %llu. Per run: Ixx, Iyy, Izz, Ixz, S and gamma times "
                     "U(%g, %g), mass U(%g, %g) kg, true delay h %+d..%+d samples, noise %.3g deg and %.3g deg/s.\n\n",
                 spec.runs, static_cast<unsigned long long>(spec.seed), 1 - spec.inertia_spread, 1 + spec.inertia_spread,
                 spec.mass_min_kg, spec.mass_max_kg, -spec.delay_error_max, spec.delay_error_max,
                 spec.noise_angle_rad * kDegPerRad, spec.noise_rate_rad_s * kDegPerRad);
    std::fprintf(md, "| controller | bounded | median RMS phi | theta | psi | p95 RMS phi | theta | psi |");
    std::fprintf(csv, "controller,runs,bounded_fraction,median_rms_phi_deg,median_rms_theta_deg,median_rms_psi_deg,"
                      "p95_rms_phi_deg,p95_rms_theta_deg,p95_rms_psi_deg");
    const std::vector<int> &errors = summary.empty() ? std::vector<int>{} : summary.front().delay_errors;
    for (int e : errors) {
        std::fprintf(md, " bounded at h%+d |", e);
        std::fprintf(csv, ",bounded_at_delay_error_%+d", e);
    }
    std::fprintf(md, "\n|---|---:|---:|---:|---:|---:|---:|---:|");
    for (size_t i = 0; i < errors.size(); ++i) std::fprintf(md, "---:|");
    std::fprintf(md, "\n");
    std::fprintf(csv, "\n");
    nlohmann::ordered_json controllers = nlohmann::ordered_json::object();
    for (size_t i = 0; i < summary.size(); ++i) {
        const ModeSummary &m = summary[i];
        std::fprintf(md, "| %s | %.1f %% |", mode_name(m.mode), 100 * m.bounded_fraction);
        for (double v : m.median_deg) std::fprintf(md, " %s |", table_number(v).c_str());
        for (double v : m.p95_deg) std::fprintf(md, " %s |", table_number(v).c_str());
        for (double v : m.bounded_by_delay) {
            if (std::isnan(v))
                std::fprintf(md, " n/a |");
            else
                std::fprintf(md, " %.1f %% |", 100 * v);
        }
        std::fprintf(md, "\n");
        std::fprintf(csv, "%s,%ld,%s", mode_name(m.mode), m.runs, number(m.bounded_fraction).c_str());
        for (double v : m.median_deg) std::fprintf(csv, ",%s", number(v).c_str());
        for (double v : m.p95_deg) std::fprintf(csv, ",%s", number(v).c_str());
        for (double v : m.bounded_by_delay) std::fprintf(csv, ",%s", std::isnan(v) ? "" : number(v).c_str());
        std::fprintf(csv, "\n");
        nlohmann::ordered_json by_delay = nlohmann::ordered_json::object();
        for (size_t j = 0; j < m.delay_errors.size(); ++j) by_delay[signed_text(m.delay_errors[j])] = json_value(m.bounded_by_delay[j]);
        controllers[mode_name(m.mode)] = {{"runs", m.runs},
                                          {"bounded_fraction", json_value(m.bounded_fraction)},
                                          {"median_rms_deg", json_values(m.median_deg)},
                                          {"p95_rms_deg", json_values(m.p95_deg)},
                                          {"bounded_by_delay_error", by_delay}};
    }
    const nlohmann::ordered_json summary_json = {{"runs", spec.runs}, {"seed", spec.seed}, {"controllers", controllers}};
    std::fprintf(js, "%s\n", summary_json.dump(2).c_str());
    std::fprintf(md, "\nRMS: last 60 %% of each run, deg, on the true state; an unbounded run (an angle reaching "
                     "%g deg) counts as infinite.\n", spec.bound_rad * kDegPerRad);
    bool good = true;
    for (std::FILE *f : {md, csv, js}) {
        good &= std::ferror(f) == 0;
        good &= std::fclose(f) == 0;
    }
    return good;
}

}  // namespace dpc::sim
