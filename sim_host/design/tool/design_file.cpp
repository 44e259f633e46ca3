#include "design_file.hpp"

#include <array>
#include <fstream>
#include <sstream>
#include <tuple>

#include <Eigen/Cholesky>
#include <Eigen/Eigenvalues>
#include <nlohmann/json.hpp>

#include "design_limits.hpp"
#include "design_section.hpp"
#include "strict_json.hpp"

namespace dpc::design {

namespace {

using namespace sim::strict_json;

/// A 6x6 (or 3x3) matrix, or its diagonal as N numbers.
template <int N>
Eigen::Matrix<double, N, N> weight(const json &j, const std::string &where) {
    if (j.is_array() && j.size() == N && !j[0].is_array()) {
        Eigen::Matrix<double, N, N> m = Eigen::Matrix<double, N, N>::Zero();
        for (int i = 0; i < N; ++i) m(i, i) = number(j[static_cast<size_t>(i)], where + "[" + std::to_string(i) + "]");
        return m;
    }
    return matrix<N, N>(j, where);
}

/// [lo, hi] with lo <= hi.
std::pair<double, double> interval(const json &j, const std::string &where) {
    if (!j.is_array() || j.size() != 2)
        fail(where, "expected an interval [lo, hi], got " + (j.is_array() ? std::to_string(j.size()) + " entries" : type_name(j)));
    const double lo = number(j[0], where + "[0]"), hi = number(j[1], where + "[1]");
    if (!(lo <= hi)) fail(where, "expected lo <= hi, got " + j.dump());
    return {lo, hi};
}

void read_lqr(const json &j, DesignFile &f) {
    Object o(j, "design.lqr");
    f.weights.Q = weight<6>(o.require("Q", "the state weight, 6x6 or its diagonal"), o.key_path("Q"));
    f.weights.R = weight<3>(o.require("R", "the input weight, 3x3 or its diagonal"), o.key_path("R"));
    o.finish();
    if (f.weights.Q != f.weights.Q.transpose() ||
        Eigen::SelfAdjointEigenSolver<MatXX>(f.weights.Q).eigenvalues().minCoeff() < -1e-12 * f.weights.Q.norm())
        fail(o.key_path("Q"), "expected a symmetric positive semidefinite matrix");
    const Eigen::LLT<MatUU> r(f.weights.R);
    if (f.weights.R != f.weights.R.transpose() || r.info() != Eigen::Success)
        fail(o.key_path("R"), "expected a symmetric positive definite matrix");
    f.lqr = true;
}


void read_required(const json &j, Requirements &r) {
    Object o(j, "design.required_margins");
    if (const json *v = o.find("delay_samples")) std::tie(r.delay_lo, r.delay_hi) = interval(*v, o.key_path("delay_samples"));
    if (const json *v = o.find("plant_mass_kg")) {
        std::tie(r.mass_lo_kg, r.mass_hi_kg) = interval(*v, o.key_path("plant_mass_kg"));
        if (!(r.mass_lo_kg > 0)) fail(o.key_path("plant_mass_kg") + "[0]", "expected a mass > 0 [kg]");
    }
    if (const json *v = o.find("input_gain")) {
        std::tie(r.gain_lo, r.gain_hi) = interval(*v, o.key_path("input_gain"));
        if (!(r.gain_lo > 0)) fail(o.key_path("input_gain") + "[0]", "expected a gain factor > 0");
    }
    if (const json *v = o.find("feedforward_too")) r.feedforward_too = boolean(*v, o.key_path("feedforward_too"));
    if (const json *v = o.find("feedforward_not_worse"))
        r.feedforward_not_worse = boolean(*v, o.key_path("feedforward_not_worse"));
    if (const json *v = o.find("no_cancellation")) r.no_cancellation = boolean(*v, o.key_path("no_cancellation"));
    if (const json *v = o.find("slowest_spectral_radius"))
        r.slowest_spectral_radius = number_in(*v, o.key_path("slowest_spectral_radius"), 0, 1, true, false,
                                              "a spectral radius in (0, 1]");
    if (const json *v = o.find("disk_margin"))
        r.disk_margin = number_in(*v, o.key_path("disk_margin"), 0, 2, false, true, "a disk margin in [0, 2)");
    o.finish();
}

/// Three numbers, each through `read`.
template <typename Read>
std::array<double, 3> triple(const json &j, const std::string &where, const Read &read) {
    if (!j.is_array() || j.size() != 3)
        fail(where, "expected 3 numbers (one per axis), got " + (j.is_array() ? std::to_string(j.size()) + " entries" : type_name(j)));
    std::array<double, 3> a{};
    for (size_t i = 0; i < 3; ++i) a[i] = read(j[i], where + "[" + std::to_string(i) + "]");
    return a;
}

DesignChoice read_choice(const json &j, const std::string &where) {
    Object o(j, where);
    DesignChoice c;
    auto factor = [](const json &v, const std::string &w) { return positive(v, w); };
    auto eigenvalue = [](const json &v, const std::string &w) {
        return number_in(v, w, -1, 1, true, true, "a real eigenvalue mu with |mu| < 1");
    };
    c.angle_gain_scale = triple(o.require("angle_gain_scale", "the factors on K's angle gains, one per axis"),
                                o.key_path("angle_gain_scale"), factor);
    c.rate_gain_scale = triple(o.require("rate_gain_scale", "the factors on K's rate gains, one per axis"),
                               o.key_path("rate_gain_scale"), factor);
    c.observer_eigenvalue = triple(o.require("observer_eigenvalues", "the eigenvalues of I - L B, one per axis"),
                                   o.key_path("observer_eigenvalues"), eigenvalue);
    c.omega0_rad_s = positive(o.require("omega0_rad_s", "the predictor pole [rad/s]"), o.key_path("omega0_rad_s"));
    c.predictor_order = static_cast<int>(
        integer_in(o.require("predictor_order", "r"), o.key_path("predictor_order"), 0, kDesignMaxOrder));
    c.filter_pole = number_in(o.require("filter_pole", "the robustness filter pole"), o.key_path("filter_pole"), 0, 1,
                              false, true, "a pole in [0, 1)");
    o.finish();
    return c;
}

void read_search(const json &j, SearchSettings &s) {
    Object o(j, "design.search");
    if (const json *v = o.find("latin_hypercube_samples"))
        s.latin_hypercube_samples = static_cast<int>(integer_in(*v, o.key_path("latin_hypercube_samples"), 0, 100000));
    if (const json *v = o.find("compass_max_evaluations"))
        s.compass_max_evaluations = static_cast<int>(integer_in(*v, o.key_path("compass_max_evaluations"), 0, 100000));
    if (const json *v = o.find("seed")) s.seed = static_cast<unsigned>(integer_in(*v, o.key_path("seed"), 0, 4294967295L));
    if (const json *v = o.find("seeds")) {
        if (!v->is_array()) fail(o.key_path("seeds"), "expected an array of design choices, got " + type_name(*v));
        for (size_t i = 0; i < v->size(); ++i)
            s.seeds.push_back(read_choice((*v)[i], o.key_path("seeds") + "[" + std::to_string(i) + "]"));
    }
    o.finish();
}

void read_design(const json &j, const json &root, DesignFile &f) {
    Object o(j, "design");
    if (const json *v = o.find("description"))
        if (!v->is_string()) fail("design.description", "expected a string, got " + type_name(*v));
    if (const json *v = o.find("lqr")) {
        sim::check_not_given(root, "K", "lqr");
        read_lqr(*v, f);
    }
    if (const json *v = o.find("observer_eigenvalues")) {
        sim::check_not_given(root, "L", "observer_eigenvalues");
        f.observer_eigenvalues = sim::read_observer_eigenvalues(*v, o.key_path("observer_eigenvalues"));
        f.place_observer = true;
    }
    if (const json *v = o.find("required_margins")) read_required(*v, f.required);
    if (const json *v = o.find("search")) read_search(*v, f.search);
    o.finish();
}

}  // namespace

std::string read_design_file(const std::string &path, DesignFile &out) {
    DesignFile f;
    f.path = path;
    std::string section;
    const std::string study_error = sim::read_study_file_with_section(path, "design", f.study, section);
    if (!study_error.empty()) return study_error;
    if (section.empty()) return path + ": (top level): missing required key 'design' (a design file's design section)";
    try {
        std::ifstream in(path, std::ios::binary);
        std::stringstream text;
        text << in.rdbuf();
        read_design(json::parse(section), json::parse(text.str(), nullptr, true, true), f);
    } catch (const FileError &e) {
        return path + ": " + e.where + ": " + e.what;
    }
    out = std::move(f);
    return "";
}

}  // namespace dpc::design
