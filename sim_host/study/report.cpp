#include "report.hpp"

#include <cinttypes>
#include <cmath>
#include <cstdio>
#include <memory>

#include "sim/evaluation.hpp"

namespace dpc::sim {

namespace {

TrackingMetrics metrics_over(const std::vector<Sample> &samples, long first_k) {
    TrackingMetrics m;
    std::array<double, 3> sum_sq{};
    for (const Sample &s : samples) {
        if (s.k < first_k) continue;
        ++m.samples;
        for (size_t a = 0; a < 3; ++a) {
            const double e = (s.x[a] - s.x_d[a]) * kDegPerRad;
            sum_sq[a] += e * e;
            m.max_deg[a] = std::fmax(m.max_deg[a], std::fabs(e));
        }
    }
    for (size_t a = 0; a < 3; ++a)
        m.rms_deg[a] = m.samples > 0 ? std::sqrt(sum_sq[a] / static_cast<double>(m.samples)) : 0.0;
    return m;
}

/// An output file that is closed on every path; close() reports write errors.
class File {
public:
    explicit File(const std::string &path) : handle_(std::fopen(path.c_str(), "w"), &std::fclose) {}
    std::FILE *get() const { return handle_.get(); }
    bool close() {
        std::FILE *raw = handle_.release();
        if (raw == nullptr) return false;
        const bool good = std::ferror(raw) == 0;
        return std::fclose(raw) == 0 && good;
    }

private:
    std::unique_ptr<std::FILE, int (*)(std::FILE *)> handle_;
};

void print_row(std::FILE *f, const double *v, size_t n) {
    for (size_t i = 0; i < n; ++i) std::fprintf(f, ",%.17g", v[i]);
}

std::string json_array(const std::array<double, 3> &v) {
    return "[" + json_number(v[0]) + ", " + json_number(v[1]) + ", " + json_number(v[2]) + "]";
}

std::string json_metrics(const TrackingMetrics &m) {
    if (m.samples == 0) return "{\"samples\": 0, \"rms_deg\": null, \"max_deg\": null}";
    return "{\"samples\": " + std::to_string(m.samples) + ", \"rms_deg\": " + json_array(m.rms_deg) +
           ", \"max_deg\": " + json_array(m.max_deg) + "}";
}

std::string fixed(double v) {
    if (!std::isfinite(v)) return "inf";
    char buf[64];
    std::snprintf(buf, sizeof buf, std::fabs(v) >= 1e5 ? "%.3g" : "%.4f", v);
    return buf;
}

}  // namespace

const char *const kTrajectoryHeader =
    "k,t,phi,theta,psi,p,q,r,phi_d,theta_d,psi_d,p_d,q_d,r_d,u1,u2,u3,d1,d2,d3,dhat1,dhat2,dhat3,dpred1,dpred2,dpred3";

const char *const kPredictionHeader = "k,t,chi1,chi2,chi3,chi4,chi5,chi6,xp1,xp2,xp3,xp4,xp5,xp6";

bool write_prediction_csv(const SimResult &r, const std::string &path) {
    File out(path);
    if (out.get() == nullptr) return false;
    std::fprintf(out.get(), "%s\n", kPredictionHeader);
    for (const Sample &s : r.samples) {
        std::fprintf(out.get(), "%ld,%.17g", s.k, s.t_s);
        print_row(out.get(), s.chi.data(), 6);
        print_row(out.get(), s.xp.data(), 6);
        std::fputc('\n', out.get());
    }
    return out.close();
}

std::string json_number(double v) {
    if (!std::isfinite(v)) return "null";
    char buf[40];
    std::snprintf(buf, sizeof buf, "%.17g", v);
    return buf;
}

RunMetrics compute_metrics(const SimResult &r) {
    RunMetrics m;
    m.whole = metrics_over(r.samples, 0);
    m.last = metrics_over(r.samples, evaluation_window_start(r.study.steps));
    m.diverged = r.stopped_at >= 0;
    for (double e : m.whole.max_deg) m.diverged |= past_divergence_limit(e);
    return m;
}

bool write_trajectory_csv(const SimResult &r, const std::string &path) {
    File out(path);
    if (out.get() == nullptr) return false;
    std::fprintf(out.get(), "%s\n", kTrajectoryHeader);
    for (const Sample &s : r.samples) {
        std::fprintf(out.get(), "%ld,%.17g", s.k, s.t_s);
        print_row(out.get(), s.x.data(), 6);
        print_row(out.get(), s.x_d.data(), 6);
        print_row(out.get(), s.u.data(), 3);
        print_row(out.get(), s.d.data(), 3);
        print_row(out.get(), s.dhat.data(), 3);
        print_row(out.get(), s.dpred.data(), 3);
        std::fputc('\n', out.get());
    }
    return out.close();
}

bool write_summary_json(const SimResult &r, const RunMetrics &m, const std::string &path) {
    File out(path);
    if (out.get() == nullptr) return false;
    const Study<double> &st = r.study;
    std::string final_state = "null";
    if (!r.samples.empty()) {
        const Sample &s = r.samples.back();
        final_state = "{\"k\": " + std::to_string(s.k) + ", \"x\": [";
        for (size_t i = 0; i < 6; ++i) final_state += (i ? ", " : "") + json_number(s.x[i]);
        final_state += "]}";
    }
    std::fprintf(out.get(),
                 "{\n"
                 "  \"controller\": \"%s\",\n"
                 "  \"precision\": \"%s\",\n"
                 "  \"plant\": \"%s\",\n"
                 "  \"discretization\": \"%s\",\n"
                 "  \"steps_requested\": %ld,\n"
                 "  \"steps_recorded\": %zu,\n"
                 "  \"sample_period_s\": %s,\n"
                 "  \"delay_steps\": %d,\n"
                 "  \"predictor_order\": %d,\n"
                 "  \"omega0_rad_s\": %s,\n"
                 "  \"mass_kg\": %s,\n"
                 "  \"plant_mass_kg\": %s,\n"
                 "  \"counter_torque_N_m\": %s,\n"
                 "  \"feedforward\": %s,\n"
                 "  \"init_status\": \"%s\",\n"
                 "  \"stop_status\": \"%s\",\n"
                 "  \"stopped_at\": %ld,\n"
                 "  \"stop_reason\": \"%s\",\n"
                 "  \"diverged\": %s,\n"
                 "  \"tracking_error_whole_run\": %s,\n"
                 "  \"tracking_error_last_60_percent\": %s,\n"
                 "  \"final\": %s\n"
                 "}\n",
                 mode_name(st.controller.mode), precision_name(r.precision), plant_kind_name(st.plant.kind),
                 discretization_name(st.discretization), st.steps, r.samples.size(),
                 json_number(st.sample_period_s).c_str(), r.delay_steps, st.controller.predictor_order,
                 json_number(st.controller.omega0_rad_s).c_str(), json_number(st.model.mass).c_str(),
                 json_number(st.plant.heli.mass).c_str(), json_number(st.model.C_mr).c_str(),
                 st.controller.feedforward ? "true" : "false",
                 status_string(r.init_status), status_string(r.stop_status), r.stopped_at, r.stop_reason,
                 m.diverged ? "true" : "false", json_metrics(m.whole).c_str(), json_metrics(m.last).c_str(),
                 final_state.c_str());
    return out.close();
}

bool write_comparison(const std::vector<ComparisonEntry> &entries, const std::string &markdown_path,
                      const std::string &csv_path) {
    File md(markdown_path), csv(csv_path);
    if (md.get() == nullptr || csv.get() == nullptr) return false;
    std::fprintf(csv.get(),
                 "controller,diverged,rms_phi_deg,rms_theta_deg,rms_psi_deg,max_phi_deg,max_theta_deg,max_psi_deg,"
                 "last60_rms_phi_deg,last60_rms_theta_deg,last60_rms_psi_deg,last60_max_phi_deg,last60_max_theta_deg,"
                 "last60_max_psi_deg\n");
    std::fprintf(md.get(),
                 "| controller | RMS phi | RMS theta | RMS psi | max phi | max theta | max psi "
                 "| last-60%% RMS phi | last-60%% RMS theta | last-60%% RMS psi |\n"
                 "|---|---:|---:|---:|---:|---:|---:|---:|---:|---:|\n");
    for (const ComparisonEntry &e : entries) {
        const RunMetrics &m = e.metrics;
        std::fprintf(csv.get(), "%s,%d", e.controller.c_str(), m.diverged ? 1 : 0);
        print_row(csv.get(), m.whole.rms_deg.data(), 3);
        print_row(csv.get(), m.whole.max_deg.data(), 3);
        print_row(csv.get(), m.last.rms_deg.data(), 3);
        print_row(csv.get(), m.last.max_deg.data(), 3);
        std::fputc('\n', csv.get());
        std::fprintf(md.get(), "| %s%s |", e.controller.c_str(), m.diverged ? " (diverges)" : "");
        for (double v : m.whole.rms_deg) std::fprintf(md.get(), " %s |", fixed(v).c_str());
        for (double v : m.whole.max_deg) std::fprintf(md.get(), " %s |", fixed(v).c_str());
        for (double v : m.last.rms_deg) std::fprintf(md.get(), " %s |", m.last.samples > 0 ? fixed(v).c_str() : "n/a");
        std::fputc('\n', md.get());
    }
    std::fprintf(md.get(),
                 "\nTracking error x(k) - x_d(k) in degrees over the run; last 60%% = k >= 0.4 N; n/a: the run "
                 "stopped before.\n");
    return md.close() && csv.close();
}

}  // namespace dpc::sim
