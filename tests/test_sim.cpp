// dpc_sim's library: the trajectory file's exact header and round-trip values, the summary
// metrics recomputed from the file, the continuous plant, and the command line parser.
#include <doctest/doctest.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "cli.hpp"
#include "report.hpp"
#include "sim/paper_study.hpp"
#include "sim/plant/discrete_plant.hpp"
#include "sim/plant/rk4_plant.hpp"
#include "simulation.hpp"
#include "support/paper_fixture.hpp"
#include "support/temp_files.hpp"

using namespace dpc;
using namespace dpc::sim;

namespace {

std::vector<std::string> split(const std::string &line) {
    std::vector<std::string> out;
    std::stringstream ss(line);
    std::string cell;
    while (std::getline(ss, cell, ',')) out.push_back(cell);
    return out;
}

}  // namespace

TEST_CASE("trajectory.csv has the exact header and values that read back bit for bit") {
    Study<double> o = paper_study<double>();
    o.steps = 120;
    const SimResult r = run_simulation(o, Precision::Double);
    REQUIRE(r.samples.size() == 120);
    const auto path = (dpc::test::fresh_temp_dir("test_csv") / "trajectory.csv").string();
    REQUIRE(write_trajectory_csv(r, path));
    std::ifstream in(path);
    std::string header;
    std::getline(in, header);
    CHECK(header ==
          "k,t,phi,theta,psi,p,q,r,phi_d,theta_d,psi_d,p_d,q_d,r_d,u1,u2,u3,d1,d2,d3,dhat1,dhat2,dhat3,dpred1,dpred2,"
          "dpred3");
    std::string line;
    long rows = 0;
    while (std::getline(in, line)) {
        const std::vector<std::string> cells = split(line);
        REQUIRE(cells.size() == 26);
        const Sample &s = r.samples[static_cast<size_t>(rows)];
        CHECK(std::stol(cells[0]) == s.k);
        for (size_t i = 0; i < 6; ++i) CHECK(std::strtod(cells[2 + i].c_str(), nullptr) == s.x[i]);
        for (size_t i = 0; i < 3; ++i) CHECK(std::strtod(cells[14 + i].c_str(), nullptr) == s.u[i]);
        CHECK(std::strtod(cells[17].c_str(), nullptr) == doctest::Approx(0.01 * std::sin(0.001 * M_PI * s.k)).epsilon(1e-15));
        ++rows;
    }
    CHECK(rows == 120);
    // x_d in the file is x_d(k), not the shifted reference the controller used.
    CHECK(r.samples[0].x_d[2] == doctest::Approx(10 * M_PI / 180).epsilon(1e-15));
    CHECK(r.samples[0].x_d[0] == 0.0);
}

TEST_CASE("summary metrics equal a recomputation from the samples, in degrees") {
    Study<double> o = paper_study<double>();
    o.steps = 1000;
    const SimResult r = run_simulation(o, Precision::Float);
    const RunMetrics m = compute_metrics(r);
    double sum = 0, peak = 0, late_sum = 0;
    long late_n = 0;
    for (const Sample &s : r.samples) {
        const double e = (s.x[1] - s.x_d[1]) * 180 / M_PI;
        sum += e * e;
        peak = std::max(peak, std::fabs(e));
        if (s.k >= 400) {
            late_sum += e * e;
            ++late_n;
        }
    }
    CHECK(m.whole.samples == 1000);
    CHECK(m.last.samples == 600);
    CHECK(m.whole.rms_deg[1] == doctest::Approx(std::sqrt(sum / 1000)).epsilon(1e-12));
    CHECK(m.whole.max_deg[1] == doctest::Approx(peak).epsilon(1e-12));
    CHECK(m.last.rms_deg[1] == doctest::Approx(std::sqrt(late_sum / late_n)).epsilon(1e-12));
    CHECK_FALSE(m.diverged);
}

TEST_CASE("the none controller is reported as diverged") {
    Study<double> o = paper_study<double>();
    o.controller.mode = Mode::None;
    o.steps = 3000;
    const SimResult r = run_simulation(o, Precision::Float);
    CHECK(compute_metrics(r).diverged);
}

TEST_CASE("the continuous plant agrees with the exact ZOH discretization under a held input") {
    // With d = 0 and inputs held over each sample, RK4 at T/10 integrates the same linear ODE
    // that e^(A_c T) solves exactly: the two plants agree to RK4's O(dt^4) local error.
    using dpc::test::MatXU;
    using dpc::test::MatXX;
    using dpc::test::VecU;
    using dpc::test::VecX;
    MatXX A_c, A;
    MatXU B_c, B;
    REQUIRE(continuous_heli_model(paper_heli_params<double>(), A_c, B_c) == Status::Ok);
    REQUIRE(discretize<double, 6, 3>(A_c, B_c, 0.01, Discretization::ZeroOrderHold, A, B) == Status::Ok);
    const VecU trim = trim_disturbance_input(paper_heli_params<double>());
    ContinuousPlant<double, 64> rk4;
    DiscretePlant<double, 64> zoh;
    VecX x0;
    x0 << 0.1, -0.05, 0.2, 0.3, -0.1, 0.05;
    REQUIRE(rk4.configure({A_c, B_c}, trim, 0.01, PlantDelay<double>::whole(30), 0.0, x0));
    REQUIRE(zoh.configure(A, B, trim, 30, x0));
    const Disturbance<double> none;  // d = 0
    double worst = 0;
    for (long k = 0; k < 500; ++k) {
        const VecU u = -trim + VecU(0.01 * std::sin(0.05 * k), -0.005, 0.2 * std::cos(0.03 * k));
        rk4.advance(u, none);
        zoh.advance(u, none);
        worst = std::max(worst, dpc::test::max_abs_diff(rk4.state(), zoh.state()));
    }
    CHECK(worst <= 1e-9);
    CHECK(worst > 0);  // they are different integrators
}

TEST_CASE("the continuous plant keeps the input for exactly h samples (0.3 s) before it acts") {
    using dpc::test::MatXU;
    using dpc::test::MatXX;
    using dpc::test::VecU;
    using dpc::test::VecX;
    MatXX A_c;
    MatXU B_c;
    REQUIRE(continuous_heli_model(paper_heli_params<double>(), A_c, B_c) == Status::Ok);
    const VecU trim = trim_disturbance_input(paper_heli_params<double>());
    ContinuousPlant<double, 64> plant;
    REQUIRE(plant.configure({A_c, B_c}, trim, 0.01, PlantDelay<double>::whole(30), 0.0, VecX::Zero()));
    const Disturbance<double> none;  // d = 0
    for (long k = 0; k < 31; ++k) {
        CHECK(plant.state().isZero(0));
        plant.advance(k == 0 ? VecU(VecU(0.01, 0, 0) - trim) : VecU(-trim), none);
    }
    CHECK(plant.state()(3) > 0.0);  // the kick of u(0) acts over [30 T, 31 T]
}

TEST_CASE("the discrete plant keeps the input for exactly h samples before it acts") {
    using dpc::test::VecU;
    using dpc::test::VecX;
    const dpc::test::ParamsD p = dpc::test::paper_params();
    DiscretePlant<double, 64> plant;
    REQUIRE(plant.configure(p.A, p.B, p.trim_input, 30, VecX::Zero()));
    const Disturbance<double> none;  // d = 0
    const VecU kick(0.01, 0, 0);
    for (long k = 0; k < 31; ++k) {
        CHECK(plant.state().isZero(0));  // the trim history -M_d exerts no net input
        plant.advance(k == 0 ? VecU(kick - p.trim_input) : VecU(-p.trim_input), none);
    }
    CHECK(plant.state()(3) != 0.0);  // u(0) acts on x(31) = A x(30) + B (u(0) + M_d)
}

TEST_CASE("the command line parser accepts the documented flags and rejects anything else") {
    CliOptions o;
    CHECK(parse_cli({"--controller", "dob-hold", "--steps", "500", "--precision", "double", "--feedforward", "--omega0",
                     "0.5", "--order", "1", "--mass", "8.2", "--plant", "continuous", "--out", "x"},
                    o) == "");
    const Study<double> &s = o.study.study;
    CHECK(s.controller.mode == Mode::DobHold);
    CHECK(s.steps == 500);
    CHECK(o.precision == Precision::Double);
    CHECK(s.controller.feedforward);
    CHECK(s.controller.omega0_rad_s == 0.5);
    CHECK(s.controller.predictor_order == 1);
    CHECK(s.model.mass == 8.2);
    CHECK(s.plant.heli.mass == 8.2);
    CHECK(s.plant.kind == PlantKind::Continuous);
    CHECK(o.out_dir == "x");
    auto error = [](std::vector<std::string> args) {
        CliOptions c;
        return parse_cli(args, c);
    };
    CHECK(error({"--out", "x"}) == "");
    // Each refusal names the flag and the value it got (or that it got none).
    CHECK(error({}) == "--out DIR is required (see --help)");
    CHECK(error({"--bogus", "--out", "x"}) == "unknown argument '--bogus' (see --help)");
    CHECK(error({"--controller", "pid", "--out", "x"}) ==
          "--controller needs one of proposed, dob-hold, corrected, classic, none, got 'pid'");
    CHECK(error({"--steps", "0", "--out", "x"}) == "--steps needs an integer in 1..1000000, got '0'");
    CHECK(error({"--steps", "1000001", "--out", "x"}) == "--steps needs an integer in 1..1000000, got '1000001'");
    CHECK(error({"--steps", "12x", "--out", "x"}) == "--steps needs an integer in 1..1000000, got '12x'");
    // white space on either side alike
    CHECK(error({"--steps", " 12", "--out", "x"}) == "--steps needs an integer in 1..1000000, got ' 12'");
    CHECK(error({"--steps", "12 ", "--out", "x"}) == "--steps needs an integer in 1..1000000, got '12 '");
    CHECK(error({"--omega0", " 0.5", "--out", "x"}) == "--omega0 needs a positive number [rad/s], got ' 0.5'");
    CHECK(error({"--steps"}) == "--steps needs an integer in 1..1000000, got no value");
    CHECK(error({"--omega0", "-1", "--out", "x"}) == "--omega0 needs a positive number [rad/s], got '-1'");
    CHECK(error({"--omega0", "nan", "--out", "x"}) == "--omega0 needs a positive number [rad/s], got 'nan'");
    CHECK(error({"--mass", "0", "--out", "x"}) == "--mass needs a positive number [kg], got '0'");
    CHECK(error({"--precision", "half", "--out", "x"}) == "--precision needs float or double, got 'half'");
    CHECK(error({"--plant", "rigid", "--out", "x"}) == "--plant needs discrete, continuous or nonlinear, got 'rigid'");
    CHECK(error({"--compare", "--controller", "none", "--out", "x"}) ==
          "--compare runs every controller; drop --controller");
    CHECK(error({"--config", "a.json", "--config", "b.json", "--out", "x"}) ==
          "--config given twice: 'a.json' and 'b.json'");
    CHECK(error({"--help"}) == "");
}
