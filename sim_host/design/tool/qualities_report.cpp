#include "qualities_report.hpp"

#include <cmath>
#include <cstdio>
#include <fstream>

#include <Eigen/SVD>

#include "plot_script.hpp"

namespace dpc::design {

namespace {

using json = nlohmann::ordered_json;

const char *const kAxes[] = {"roll", "pitch", "yaw"};

/// A finite number, or null (an infinite margin, a figure that does not exist).
json number(double v) { return std::isfinite(v) ? json(v) : json(nullptr); }
json pair(double a, double b) { return json::array({number(a), number(b)}); }
double dB(double factor) { return 20 * std::log10(factor); }

/// v with `decimals` decimals ("+" first when `sign`); "-" for NaN, "inf" for infinite.
std::string format(int decimals, double v, bool sign = false) {
    if (!std::isfinite(v)) return std::isnan(v) ? "-" : (v > 0 ? "inf" : "-inf");
    char s[64];
    std::snprintf(s, sizeof s, sign ? "%+.*f" : "%.*f", decimals, v);
    return s;
}

std::string channel_line(const char *axis, const LoopAtATime &c) {
    char s[300];
    std::snprintf(s, sizeof s, "      %-6s %7s .. %-7s  %8s .. %-8s %7s deg at %-8s %9s ms at %s rad/s\n", axis,
                  format(3, c.gain.down).c_str(), format(3, c.gain.up).c_str(),
                  format(2, dB(c.gain.down), true).c_str(), format(2, dB(c.gain.up), true).c_str(),
                  format(2, c.phase_margin_deg).c_str(), format(3, c.phase_margin_rad_s).c_str(),
                  format(1, c.delay_margin_ms).c_str(), format(2, c.delay_margin_rad_s).c_str());
    return s;
}

std::string step_cell(const StepMetrics &m) {
    return format(2, m.rise_time_s) + " / " + format(1, m.overshoot_pct) + " / " +
           format(2, m.settling_time_s);
}

std::string corner_line(const CornerQualities &c) {
    char s[400];
    if (!c.stable) {
        std::snprintf(s, sizeof s, "      %-16s %.6f  unstable\n", c.corner.c_str(), c.damping.spectral_radius);
        return s;
    }
    std::snprintf(s, sizeof s, "      %-16s %.6f %7s   %6s at %-8s %-20s %-20s %s\n", c.corner.c_str(),
                  c.damping.spectral_radius, format(2, c.damping.time_constant_s).c_str(),
                  format(3, c.damping.least_damping_ratio).c_str(),
                  format(2, c.damping.least_damped_frequency_rad_s).c_str(), step_cell(c.steps[0].metrics).c_str(),
                  step_cell(c.steps[1].metrics).c_str(), step_cell(c.steps[2].metrics).c_str());
    return s;
}

std::string margins_text(const InputMargins &m) {
    std::string s = "    loop at a time (one channel broken at the plant input, the other two closed):\n"
                    "      channel  gain margin [-]      [dB]                 phase margin            delay margin\n";
    for (int i = 0; i < 3; ++i) s += channel_line(kAxes[i], m.channels[static_cast<size_t>(i)]);
    char line[400];
    std::snprintf(line, sizeof line,
                  "    disk margin, all three channels at once: %s, gain %s .. %s, phase +-%s deg (peak at %s rad/s)\n"
                  "    Ms %s at %s rad/s, Mt %s at %s rad/s\n"
                  "    one factor on all three channels: %s .. %s; one delay on all three: -%s .. +%s samples (exact)\n",
                  format(4, m.disk.alpha).c_str(), format(3, m.disk.gain_lo).c_str(),
                  format(3, m.disk.gain_hi).c_str(), format(2, m.disk.phase_deg).c_str(),
                  format(3, m.disk.frequency_rad_s).c_str(), format(3, m.sensitivity.value).c_str(),
                  format(3, m.sensitivity.frequency_rad_s).c_str(),
                  format(3, m.complementary_sensitivity.value).c_str(),
                  format(3, m.complementary_sensitivity.frequency_rad_s).c_str(),
                  format(3, m.uniform.gain.down).c_str(), format(3, m.uniform.gain.up).c_str(),
                  format(3, m.uniform.delay_less_samples).c_str(),
                  format(3, m.uniform.delay_more_samples).c_str());
    s += line;
    if (std::isnan(m.disturbance_loop[0].frequency_rad_s) && std::isnan(m.disturbance_loop[1].frequency_rad_s) &&
        std::isnan(m.disturbance_loop[2].frequency_rad_s))
        return s;
    s += "    disturbance-observer loop Q at -180 deg, which alone would lose stability at the factor 1 + 1/|Q|:\n     ";
    for (int i = 0; i < 3; ++i) {
        const DisturbanceLoopBound &b = m.disturbance_loop[static_cast<size_t>(i)];
        s += std::string(" ") + kAxes[i] + " |Q| " + format(3, b.magnitude) + " at " + format(2, b.frequency_rad_s) +
             " rad/s (factor " + format(3, b.gain_bound) + ")" + (i < 2 ? "," : "\n");
    }
    return s;
}

json channel_json(const LoopAtATime &c) {
    json crossovers = json::array();
    for (double w : c.gain_crossovers_rad_s) crossovers.push_back(w);
    return {{"gain_margin", pair(c.gain.down, c.gain.up)},
            {"gain_margin_dB", pair(dB(c.gain.down), dB(c.gain.up))},
            {"gain_margin_rad_s", pair(c.gain.down_rad_s, c.gain.up_rad_s)},
            {"phase_margin_deg", number(c.phase_margin_deg)},
            {"phase_margin_rad_s", number(c.phase_margin_rad_s)},
            {"delay_margin_ms", number(c.delay_margin_ms)},
            {"delay_margin_rad_s", number(c.delay_margin_rad_s)},
            {"gain_crossovers_rad_s", crossovers}};
}

json corner_json(const CornerQualities &c) {
    json steps = nullptr;
    if (c.stable) {
        steps = json::object();
        for (int a = 0; a < 3; ++a) {
            const StepMetrics &m = c.steps[static_cast<size_t>(a)].metrics;
            steps[kAxes[a]] = {{"rise_time_s", number(m.rise_time_s)},
                               {"overshoot_pct", number(m.overshoot_pct)},
                               {"settling_time_s", number(m.settling_time_s)},
                               {"coupling_deg", number(m.coupling_deg)}};
        }
    }
    return {{"stable", c.stable},
            {"spectral_radius", number(c.damping.spectral_radius)},
            {"time_constant_s", number(c.damping.time_constant_s)},
            {"least_damping_ratio", number(c.damping.least_damping_ratio)},
            {"least_damped_rad_s", number(c.damping.least_damped_frequency_rad_s)},
            {"steps", steps}};
}

json rms_json(const Tracking &t) {
    return t.diverged ? json(nullptr) : json::array({t.rms_deg[0], t.rms_deg[1], t.rms_deg[2]});
}

json split_json(const TrackingSplit &s) {
    return {{"reference_alone", rms_json(s.reference_alone)},
            {"reference_alone_feedforward", rms_json(s.reference_alone_feedforward)},
            {"disturbance_alone", rms_json(s.disturbance_alone)},
            {"both", rms_json(s.both)},
            {"both_feedforward", rms_json(s.both_feedforward)},
            {"correlation", json::array({s.correlation[0], s.correlation[1], s.correlation[2]})},
            {"correlation_feedforward",
             json::array({s.correlation_feedforward[0], s.correlation_feedforward[1], s.correlation_feedforward[2]})}};
}

bool write(const std::string &path, const std::string &text) {
    std::ofstream out(path, std::ios::binary);
    out << text;
    out.close();
    return static_cast<bool>(out);
}

std::string loop_response_csv(const FlyingQualities &q) {
    std::string s =
        "omega_rad_s,l_roll_re,l_roll_im,l_pitch_re,l_pitch_im,l_yaw_re,l_yaw_im,sigma_S_1,sigma_S_2,sigma_S_3,"
        "sigma_T_1,sigma_T_2,sigma_T_3\n";
    char line[600];
    for (size_t k = 0; k < q.response.omega_rad_s.size(); ++k) {
        const Mat3c &L = q.response.loop[k];
        const Mat3c S = input_sensitivity(L), T = Mat3c::Identity() - S;
        const Eigen::Vector3d sS = Eigen::JacobiSVD<Mat3c>(S).singularValues(), sT = Eigen::JacobiSVD<Mat3c>(T).singularValues();
        int n = std::snprintf(line, sizeof line, "%.10g", q.response.omega_rad_s[k]);
        for (int i = 0; i < 3; ++i) {
            const std::complex<double> l = loop_at_a_time(L, i);
            n += std::snprintf(line + n, sizeof line - static_cast<size_t>(n), ",%.10g,%.10g", l.real(), l.imag());
        }
        for (int i = 0; i < 3; ++i) n += std::snprintf(line + n, sizeof line - static_cast<size_t>(n), ",%.10g", sS(i));
        for (int i = 0; i < 3; ++i) n += std::snprintf(line + n, sizeof line - static_cast<size_t>(n), ",%.10g", sT(i));
        s += line;
        s += "\n";
    }
    return s;
}

std::string steps_csv(const FlyingQualities &q) {
    std::string s = "corner,stable,axis,t_s,phi_deg,theta_deg,psi_deg\n";
    char line[200];
    for (const CornerQualities &c : q.corners)
        for (int a = 0; a < 3; ++a) {
            const StepTrace &t = c.steps[static_cast<size_t>(a)];
            for (size_t k = 0; k < t.t_s.size(); ++k) {
                std::snprintf(line, sizeof line, "%s,%d,%s,%.4f,%.6g,%.6g,%.6g\n", c.corner.c_str(), c.stable ? 1 : 0,
                              kAxes[a], t.t_s[k], t.angle_deg[k][0], t.angle_deg[k][1], t.angle_deg[k][2]);
                s += line;
            }
        }
    return s;
}

}  // namespace

std::string qualities_text(const std::vector<FlyingQualities> &modes) {
    std::string s = "Flying qualities (margins: the loop broken at the plant input, nominal plant; damping and " +
                    format(0, kStepSize_deg) + " deg attitude steps at nominal and at the required corners)\n";
    for (const FlyingQualities &q : modes) {
        s += std::string("  ") + mode_name(q.mode) + "\n";
        if (q.nominal_stable)
            s += margins_text(q.margins);
        else
            s += "    no margins: the nominal loop is unstable\n";
        s += "    corner           rho       tau [s]  least zeta at rad/s  "
             "roll: rise [s] / overshoot [%] / 2 % settling [s], pitch, yaw\n";
        for (const CornerQualities &c : q.corners) s += corner_line(c);
    }
    return s;
}

json qualities_json(const FlyingQualities &q) {
    json j = json::object();
    if (q.nominal_stable) {
        const InputMargins &m = q.margins;
        json channels = json::object();
        for (int i = 0; i < 3; ++i) channels[kAxes[i]] = channel_json(m.channels[static_cast<size_t>(i)]);
        j["loop_at_a_time"] = channels;
        j["disk_margin"] = {{"alpha", number(m.disk.alpha)},
                            {"gain", pair(m.disk.gain_lo, m.disk.gain_hi)},
                            {"phase_deg", number(m.disk.phase_deg)},
                            {"frequency_rad_s", number(m.disk.frequency_rad_s)}};
        j["sensitivity"] = {{"Ms", number(m.sensitivity.value)},
                            {"Ms_rad_s", number(m.sensitivity.frequency_rad_s)},
                            {"Mt", number(m.complementary_sensitivity.value)},
                            {"Mt_rad_s", number(m.complementary_sensitivity.frequency_rad_s)}};
        j["uniform"] = {{"input_gain", pair(m.uniform.gain.down, m.uniform.gain.up)},
                        {"input_gain_rad_s", pair(m.uniform.gain.down_rad_s, m.uniform.gain.up_rad_s)},
                        {"delay_samples", pair(-m.uniform.delay_less_samples, m.uniform.delay_more_samples)}};
        json loop = json::object();
        for (int i = 0; i < 3; ++i) {
            const DisturbanceLoopBound &b = m.disturbance_loop[static_cast<size_t>(i)];
            loop[kAxes[i]] = {{"crossing_rad_s", number(b.frequency_rad_s)},
                              {"magnitude", number(b.magnitude)},
                              {"gain_bound", number(b.gain_bound)}};
        }
        j["disturbance_loop"] = loop;
    } else {
        for (const char *key : {"loop_at_a_time", "disk_margin", "sensitivity", "uniform", "disturbance_loop"}) j[key] = nullptr;
    }
    json corners = json::object();
    for (const CornerQualities &c : q.corners) corners[c.corner] = corner_json(c);
    j["corners"] = corners;
    j["tracking_split"] = split_json(q.tracking);
    return j;
}

std::string write_quality_plots(const std::string &dir, const FlyingQualities &q, const std::string &report,
                                const std::string &title) {
    if (!q.nominal_stable) return std::string("mode ") + mode_name(q.mode) + ": the nominal loop is unstable, no margins to draw";
    const std::string files[][2] = {{dir + "/loop_response.csv", loop_response_csv(q)},
                                    {dir + "/steps.csv", steps_csv(q)},
                                    {dir + "/report.json", report}};
    for (const auto &f : files)
        if (!write(f[0], f[1])) return f[0] + ": cannot write the file";
    std::string command;
    if (!sim::run_plot_script(DPC_QUALITIES_PLOT, {dir, mode_name(q.mode), title}, command))
        return "plotting failed (" + command + "); python3-matplotlib installed?";
    return "";
}

}  // namespace dpc::design
