// dpc_design's design files: the shipped paper design reproduces Table II and MODEL.md
// section 6's poles; an LQR design is the Riccati solution and places the observer; and
// every kind of mistake in a file is refused with a message naming the file and the key.
#include <doctest/doctest.h>

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <array>
#include <cmath>
#include <fstream>
#include <string>
#include <vector>

#include "design_build.hpp"
#include "design_file.hpp"
#include "dpc/paper_config.hpp"
#include "riccati.hpp"
#include "robust_search.hpp"
#include "support/design_fixture.hpp"
#include "support/shipped_files.hpp"

using namespace dpc;
using namespace dpc::test;
namespace dd = dpc::design;

namespace {


dd::BuiltDesign built_from(const std::string &path) {
    dd::DesignFile f;
    REQUIRE(dd::read_design_file(path, f) == "");
    dd::BuiltDesign b;
    REQUIRE(dd::build_design(f, b) == "");
    return b;
}

std::vector<double> sorted_abs(const Eigen::MatrixXd &m) {
    const Eigen::VectorXcd ev = m.eigenvalues();
    std::vector<double> v;
    for (Eigen::Index i = 0; i < ev.size(); ++i) v.push_back(std::abs(ev(i)));
    std::sort(v.begin(), v.end());
    return v;
}

/// The error a design file with this text gets, from reading or from building.
std::string error_of(const std::string &name, const std::string &text) {
    const std::string path = std::string(DPC_BINARY_DIR) + "/" + name;
    std::ofstream(path) << text;
    dd::DesignFile f;
    std::string e = dd::read_design_file(path, f);
    if (!e.empty()) return e;
    dd::BuiltDesign b;
    return dd::build_design(f, b);
}

}  // namespace

TEST_CASE("paper.json reproduces Table II's gains and the paper configuration exactly") {
    const dd::BuiltDesign b = built_from(design_file("paper.json"));
    ParamsD paper;
    REQUIRE(paper_controller_params(paper_heli_params<double>(), Discretization::Euler, paper) == Status::Ok);
    CHECK(b.design.K == paper_feedback_gain<double>());
    CHECK(b.design.L == paper_observer_gain<double>());
    CHECK(b.design.A == paper.A);
    CHECK(b.design.B == paper.B);
    CHECK(b.design.trim_input == paper.trim_input);
    CHECK(b.design.delay_steps == 30);
    CHECK(b.design.predictor_order == 2);
    CHECK(b.design.omega0_rad_s == 0.35);
    CHECK(b.design.filter_pole == 0);
    CHECK(b.design.mode == Mode::Proposed);
}

TEST_CASE("paper.json's poles are MODEL.md section 6's") {
    const dd::BuiltDesign b = built_from(design_file("paper.json"));
    CHECK(std::fabs(sorted_abs(b.design.A - b.design.B * b.design.K).back() - 0.997417) <= 0.5e-6);
    const Eigen::VectorXcd obs = (Eigen::Matrix3d::Identity() - b.design.L * b.design.B).eigenvalues();
    std::vector<double> mu;
    for (int i = 0; i < 3; ++i) {
        CHECK(obs(i).imag() == 0);
        mu.push_back(obs(i).real());
    }
    std::sort(mu.begin(), mu.end());
    const double expected[3] = {0.25443, 0.36148, 0.94818};
    for (int i = 0; i < 3; ++i) CHECK(std::fabs(mu[static_cast<size_t>(i)] - expected[i]) <= 0.5e-5);
}

TEST_CASE("lqr.json: K is the DARE's stabilizing solution, confirmed by Newton's method, and L places I - L B") {
    dd::DesignFile f;
    REQUIRE(dd::read_design_file(design_file("lqr.json"), f) == "");
    REQUIRE(f.lqr);
    REQUIRE(f.place_observer);
    dd::BuiltDesign b;
    REQUIRE(dd::build_design(f, b) == "");
    CHECK(b.riccati.residual < 1e-10);
    CHECK(dd::dare_residual(b.design.A, b.design.B, f.weights.Q, f.weights.R, b.riccati.P) < 1e-10);
    REQUIRE(b.riccati_check.error == "");
    CHECK((b.riccati_check.P - b.riccati.P).norm() <= 1e-9 * b.riccati.P.norm());
    CHECK(b.design.K == b.riccati.K);
    CHECK(sorted_abs(b.design.A - b.design.B * b.design.K).back() < 1);
    const Eigen::Matrix3d err = Eigen::Matrix3d::Identity() - b.design.L * b.design.B;
    for (int i = 0; i < 3; ++i)
        for (int j = 0; j < 3; ++j) CHECK(std::fabs(err(i, j) - (i == j ? f.observer_eigenvalues(i) : 0)) <= 1e-12);
}

TEST_CASE("a design file's requirements and search seeds are read as given") {
    const std::string path = std::string(DPC_BINARY_DIR) + "/requirements_and_seeds.json";
    std::ofstream(path) << R"({"design": {"required_margins": {"input_gain": [0.5, 1.7], "slowest_spectral_radius": 0.998,
        "disk_margin": 0.5, "feedforward_not_worse": true, "no_cancellation": true},
        "search": {"seeds": [{"angle_gain_scale": [1, 2, 3], "rate_gain_scale": [4, 5, 6],
        "observer_eigenvalues": [0.9, 0.95, 0.99], "omega0_rad_s": 0.3, "predictor_order": 1, "filter_pole": 0.9}]}}})";
    dd::DesignFile f;
    REQUIRE(dd::read_design_file(path, f) == "");
    CHECK(f.required.gain_hi == 1.7);
    CHECK(f.required.slowest_spectral_radius == 0.998);
    CHECK(f.required.disk_margin == 0.5);
    CHECK(f.required.feedforward_not_worse);
    CHECK(f.required.no_cancellation);
    REQUIRE(f.search.seeds.size() == 1);
    const dd::DesignChoice &c = f.search.seeds[0];
    CHECK(c.angle_gain_scale == std::array<double, 3>{{1, 2, 3}});
    CHECK(c.rate_gain_scale == std::array<double, 3>{{4, 5, 6}});
    CHECK(c.observer_eigenvalue == std::array<double, 3>{{0.9, 0.95, 0.99}});
    CHECK(c.omega0_rad_s == 0.3);
    CHECK(c.predictor_order == 1);
    CHECK(c.filter_pole == 0.9);
}

TEST_CASE("design-file mistakes are refused with a message naming the file and the key") {
    struct Case {
        const char *name, *text, *expected;
    };
    const Case cases[] = {
        {"no_design.json", R"({"delay_s": 0.3})", "missing required key 'design'"},
        {"unknown_key.json", R"({"design": {"lqrr": {}}})", "design.lqrr: unknown key"},
        {"unknown_study_key.json", R"({"controler": {}, "design": {}})", "controler: unknown key"},
        {"wrong_type.json", R"({"design": {"observer_eigenvalues": [0.9, "fast", 0.9]}})",
         "design.observer_eigenvalues[1]: expected a number"},
        {"unstable_observer.json", R"({"design": {"observer_eigenvalues": [0.9, 1.0, 0.9]}})",
         "design.observer_eigenvalues[1]: expected a real eigenvalue mu with |mu| < 1"},
        {"q_shape.json", R"({"design": {"lqr": {"Q": [1, 1, 1], "R": [1, 1, 1]}}})", "design.lqr.Q: expected a 6x6 matrix"},
        {"q_indefinite.json", R"({"design": {"lqr": {"Q": [1, 1, 1, -1, 1, 1], "R": [1, 1, 1]}}})",
         "design.lqr.Q: expected a symmetric positive semidefinite matrix"},
        {"r_singular.json", R"({"design": {"lqr": {"Q": [1, 1, 1, 1, 1, 1], "R": [1, 0, 1]}}})",
         "design.lqr.R: expected a symmetric positive definite matrix"},
        {"k_twice.json",
         R"({"controller": {"K": [[1,0,0,1,0,0],[0,1,0,0,1,0],[0,0,1,0,0,1]]}, "design": {"lqr": {"Q": [1,1,1,1,1,1], "R": [1,1,1]}}})",
         "controller.K: given, but design.lqr makes it"},
        {"order_too_high.json", R"({"controller": {"predictor_order": 29}, "design": {}})", "controller.predictor_order: "},
        {"omega0_too_fast.json", R"({"controller": {"omega0_rad_s": 250}, "design": {}})", "controller.omega0_rad_s: "},
        {"margin_interval.json", R"({"design": {"required_margins": {"plant_mass_kg": [15, 8]}}})",
         "design.required_margins.plant_mass_kg: expected lo <= hi"},
        {"unstable_k.json", R"({"controller": {"K": [[0,0,0,0,0,0],[0,0,0,0,0,0],[0,0,0,0,0,0]]}, "design": {}})",
         "controller.K: dpc_init rejects the configuration"},
        {"damping_above_one.json", R"({"design": {"required_margins": {"slowest_spectral_radius": 1.2}}})",
         "design.required_margins.slowest_spectral_radius: expected a spectral radius in (0, 1]"},
        {"disk_negative.json", R"({"design": {"required_margins": {"disk_margin": -0.1}}})",
         "design.required_margins.disk_margin: expected a disk margin in [0, 2)"},
        {"cancellation_type.json", R"({"design": {"required_margins": {"no_cancellation": 1}}})",
         "design.required_margins.no_cancellation: expected true or false"},
        {"seeds_type.json", R"({"design": {"search": {"seeds": {}}}})",
         "design.search.seeds: expected an array of design choices"},
        {"seed_missing_key.json", R"({"design": {"search": {"seeds": [{"angle_gain_scale": [1, 1, 1]}]}}})",
         "design.search.seeds[0]: missing required key 'rate_gain_scale'"},
        {"seed_bad_factor.json",
         R"({"design": {"search": {"seeds": [{"angle_gain_scale": [1, 0, 1], "rate_gain_scale": [1, 1, 1],
             "observer_eigenvalues": [0.9, 0.9, 0.9], "omega0_rad_s": 0.3, "predictor_order": 1, "filter_pole": 0}]}}})",
         "design.search.seeds[0].angle_gain_scale[1]: expected a number > 0"},
    };
    for (const Case &c : cases) {
        CAPTURE(c.name);
        const std::string e = error_of(c.name, c.text);
        CAPTURE(e);
        CHECK(e.find(c.name) != std::string::npos);  // the file
        CHECK(e.find(c.expected) != std::string::npos);  // the key and what was expected
        CHECK(e.find('\n') == std::string::npos);
    }
}

TEST_CASE("robust.json is the robust search's design that test_design_robust.cpp simulates at the edges") {
    const dd::BuiltDesign b = built_from(design_file("robust.json"));
    const ParamsD searched = robust_json_design();  // the same rounded choice as test_design_robust.cpp
    CHECK((b.design.K - searched.K).cwiseAbs().maxCoeff() <= 1e-15);  // K's rows written as decimal products
    CHECK(b.design.L == searched.L);
    CHECK(b.design.A == searched.A);
    CHECK(b.design.B == searched.B);
    CHECK(b.design.predictor_order == searched.predictor_order);
    CHECK(b.design.omega0_rad_s == searched.omega0_rad_s);
    CHECK(b.design.filter_pole == searched.filter_pole);
    CHECK(b.design.mode == searched.mode);
}
