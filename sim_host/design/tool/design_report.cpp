#include "design_report.hpp"

#include <cmath>
#include <complex>
#include <cstdio>

#include <Eigen/Eigenvalues>
#include <nlohmann/json.hpp>

#include "qualities_report.hpp"
#include "report.hpp"
#include "simulation.hpp"
#include "tracking.hpp"

namespace dpc::design {

namespace {

std::string fixed(int decimals, double v) {
    char s[64];
    std::snprintf(s, sizeof s, "%.*f", decimals, v);
    return s;
}
std::string sci(double v) {
    char s[64];
    std::snprintf(s, sizeof s, "%.2e", v);
    return s;
}
std::string general(double v) {
    char s[64];
    std::snprintf(s, sizeof s, "%.9g", v);
    return s;
}

std::string matrix_text(const Eigen::MatrixXd &m) {
    std::string s;
    for (Eigen::Index i = 0; i < m.rows(); ++i) {
        s += "   ";
        for (Eigen::Index j = 0; j < m.cols(); ++j) {
            char e[32];
            std::snprintf(e, sizeof e, " %14.9g", m(i, j));
            s += e;
        }
        s += "\n";
    }
    return s;
}

std::string eigenvalues_text(const Eigen::MatrixXd &m) {
    const Eigen::VectorXcd ev = m.eigenvalues();
    std::string s;
    for (Eigen::Index i = 0; i < ev.size(); ++i) {
        const std::complex<double> z = ev(i);
        s += "    " + fixed(6, z.real()) + (z.imag() < 0 ? " - " : " + ") + fixed(6, std::fabs(z.imag())) + "i" +
             "   |z| = " + fixed(6, std::abs(z)) + "\n";
    }
    return s;
}

std::string gain_method(const DesignFile &f, const BuiltDesign &b) {
    if (b.from_robust_search)
        return "K, L, the predictor and the filter: the robust search's best design (above), from the file's K rows\n";
    if (!f.lqr) return "K as given (controller.K)\n";
    const RiccatiSolution &r = b.riccati, &n = b.riccati_check;
    std::string s = "K by discrete LQR (design.lqr): DARE solved by structure-preserving doubling, " +
                    std::to_string(r.iterations) + " iterations, stopped at a relative change of P of " +
                    sci(r.relative_change) + " (tolerance 1e-14); relative DARE residual " +
                    sci(r.residual) + " (accepted below 1e-10, with A - B K Schur)\n";
    if (n.error.empty())
        s += "  second method, Hewer's Newton iteration from that K: " + std::to_string(n.iterations) +
             " iterations, ||P_newton - P||_F / ||P||_F = " + sci((n.P - r.P).norm() / r.P.norm()) + "\n";
    else
        s += "  second method, Hewer's Newton iteration: " + n.error + "\n";
    return s;
}

/// An edge; `offset`: a signed offset from nominal (delay, dB), else a value (mass, factor).
std::string edge(const StableRange &r, bool lo, int decimals, bool offset) {
    const double v = lo ? r.lo : r.hi;
    char s[64];
    std::snprintf(s, sizeof s, offset ? "%+.*f" : "%.*f", decimals, v);
    return std::string(s) + ((lo ? r.lo_at_limit : r.hi_at_limit) ? " (searched range's end)" : "");
}

std::string range_text(const StableRange &r, int decimals, bool offset) {
    if (r.empty) return "empty (the nominal loop is unstable)";
    return "[" + edge(r, true, decimals, offset) + ", " + edge(r, false, decimals, offset) + "]";
}

std::string margins_text(const Margins &m) {
    std::string s;
    for (const ModeMargins &mm : m.modes) {
        s += std::string("  ") + mode_name(mm.mode) + "\n";
        s += "    spectral radius at nominal  " + fixed(6, mm.rho_nominal) + "\n";
        s += "    delay_samples  [samples - h] " + range_text(mm.delay_samples, 0, true) + "\n";
        s += "    delay_fraction [samples - h] " + range_text(mm.delay_fraction, 2, true) + "\n";
        s += "    plant_mass_kg  [kg]          " + range_text(mm.plant_mass_kg, 2, false) + "\n";
        s += "    input_gain     [-]           " + range_text(mm.input_gain, 3, false) + "\n";
        s += "    input_gain     [dB]          " + range_text(mm.input_gain_dB, 2, true) + "\n";
    }
    return s;
}

nlohmann::ordered_json interval_json(const StableRange &r) {
    if (r.empty) return nlohmann::ordered_json::array({nullptr, nullptr});
    return nlohmann::ordered_json::array({r.lo, r.hi});
}

std::string axes_text(const Tracking &t) {
    return t.diverged ? "diverged" : fixed(4, t.rms_deg[0]) + " / " + fixed(4, t.rms_deg[1]) + " / " + fixed(4, t.rms_deg[2]);
}

/// The paper scenario's error by superposition, and what feedforward does to each part.
std::string split_text(const TrackingSplit &t) {
    std::string s = "Tracking of the paper scenario split by superposition (double, last 60 % RMS phi / theta / psi "
                    "[deg]; e = e_ref + e_dist, rms^2 = rms_ref^2 + rms_dist^2 + 2 c rms_ref rms_dist):\n";
    s += "  reference alone          " + axes_text(t.reference_alone) + "   with feedforward " +
         axes_text(t.reference_alone_feedforward) + "\n";
    s += "  disturbance alone        " + axes_text(t.disturbance_alone) + "   (feedforward acts on the reference only)\n";
    s += "  both                     " + axes_text(t.both) + "   with feedforward " + axes_text(t.both_feedforward) + "\n";
    s += "  correlation c            " + fixed(3, t.correlation[0]) + " / " + fixed(3, t.correlation[1]) + " / " +
         fixed(3, t.correlation[2]) + "   with feedforward " + fixed(3, t.correlation_feedforward[0]) + " / " +
         fixed(3, t.correlation_feedforward[1]) + " / " + fixed(3, t.correlation_feedforward[2]) + "\n";
    return s;
}

}  // namespace

StudyTracking study_tracking(const DesignFile &f) {
    const sim::SimResult run = sim::run_simulation(f.study.study, sim::Precision::Float);
    const sim::RunMetrics m = sim::compute_metrics(run);
    StudyTracking t;
    t.rms_deg = m.last.rms_deg;
    t.diverged = m.diverged;
    return t;
}

std::string text_report(const DesignFile &f, const BuiltDesign &b, const Margins &margins,
                        const std::vector<FlyingQualities> &qualities, const StudyTracking &tracking) {
    const Design &d = b.design;
    std::string s = "dpc_design " + f.path + "\n";
    s += "  T = " + general(d.sample_period_s) + " s, h = " + std::to_string(d.delay_steps) +
         " samples, mode " + mode_name(d.mode) + "\n\n";
    s += "Gains\n  " + gain_method(f, b);
    s += "  K =\n" + matrix_text(d.K);
    const char *observer = b.from_robust_search ? "placed: eig(I - L B) = the search's observer eigenvalues"
                           : f.place_observer   ? "placed: eig(I - L B) = design.observer_eigenvalues"
                                                : "as given (controller.L)";
    s += std::string("  L ") + observer + "\n  L =\n" + matrix_text(d.L);
    s += "  predictor r = " + std::to_string(d.predictor_order) + ", omega0 = " + general(d.omega0_rad_s) +
         " rad/s (omega0 T = " + general(d.omega0_rad_s * d.sample_period_s) + "), filter pole " +
         general(d.filter_pole) + "\n\n";
    s += "Poles\n  eig(A - B K)\n" + eigenvalues_text(d.A - d.B * d.K);
    s += "  eig(I - L B)\n" + eigenvalues_text(MatUU(MatUU::Identity() - d.L * d.B));
    s += "  predictor: 1 - omega0 T = " + fixed(6, 1 - d.omega0_rad_s * d.sample_period_s) + " (multiplicity " +
         std::to_string(d.predictor_order + 1) + ")\n\n";
    s += "Exact margins (spectral radius of the closed loop; each property alone, the rest nominal)\n";
    s += margins_text(margins);
    s += "\n" + qualities_text(qualities);
    s += std::string("\nTracking of the file's study (") + mode_name(d.mode) +
         ", float, last 60 % RMS) phi / theta / psi [deg]: " + fixed(4, tracking.rms_deg[0]) + " / " +
         fixed(4, tracking.rms_deg[1]) + " / " + fixed(4, tracking.rms_deg[2]) +
         (tracking.diverged ? " (diverged)" : "") + "\n";
    s += split_text(qualities[static_cast<size_t>(d.mode)].tracking);
    return s;
}

std::string margins_json(const Margins &margins, const std::vector<FlyingQualities> &qualities) {
    nlohmann::ordered_json modes = nlohmann::ordered_json::object();
    for (size_t i = 0; i < margins.modes.size(); ++i) {
        const ModeMargins &mm = margins.modes[i];
        nlohmann::ordered_json m = {{"delay_samples", interval_json(mm.delay_samples)},
                                    {"delay_fraction", interval_json(mm.delay_fraction)},
                                    {"plant_mass_kg", interval_json(mm.plant_mass_kg)},
                                    {"input_gain", interval_json(mm.input_gain)},
                                    {"spectral_radius", mm.rho_nominal}};
        if (i < qualities.size()) m.update(qualities_json(qualities[i]));
        modes[mode_name(mm.mode)] = m;
    }
    return nlohmann::ordered_json{{"margins", modes}}.dump(2) + "\n";
}

}  // namespace dpc::design
