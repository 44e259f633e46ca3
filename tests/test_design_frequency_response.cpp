// The loop broken at the plant input, two ways:
//  - its state-space model, closed again (w = v), has the spectral radius of the
//    closed-loop matrix the margins are built on (which test_design_closed_loop.cpp checks
//    against the real controller);
//  - the frequency response that the margins use (the controller's transfer-function form,
//    frequency_response.hpp) equals that state-space model's, -C (zI - A)^-1 B by Hessenberg
//    solves, in every mode, with and without the robustness filter, against mismatched
//    plants (mass, per-channel gains, whole and fractional delays).
#include <doctest/doctest.h>

#include <complex>
#include <string>

#include "frequency_response.hpp"
#include "margins.hpp"
#include "spectral_radius.hpp"
#include "support/design_fixture.hpp"
#include "support/state_space_response.hpp"

using namespace dpc;
using namespace dpc::test;
namespace dd = dpc::design;

namespace {

struct Case {
    Mode mode;
    double filter_pole, mass_kg, delay_steps;
    VecU gain;
};

dd::TruePlant plant_of(const ParamsD &p, const Case &c) {
    dd::TruePlant plant = dd::plant_with_mass(p, dd::PlantFamily{}, c.mass_kg);
    plant.delay_steps = c.delay_steps;
    plant.input_gain = c.gain;
    return plant;
}

const Case kCases[] = {
    {Mode::Proposed, 0, 10, 30, VecU::Ones()},         {Mode::Proposed, 0.9, 12, 31.4, VecU(1.3, 0.8, 1.1)},
    {Mode::DobHold, 0, 9, 29, VecU(0.9, 1.2, 1)},       {Mode::Corrected, 0, 10, 30, VecU::Ones()},
    {Mode::Corrected, 0.95, 14, 28.5, VecU(1, 1, 1.6)}, {Mode::Classic, 0, 11, 30.2, VecU(0.7, 1, 1)},
    {Mode::None, 0, 10, 30, VecU::Ones()},              {Mode::Proposed, 0.5, 10, 0.6, VecU::Ones()},
};

}  // namespace

TEST_CASE("the loop broken at the input, closed again, has the closed loop's spectral radius") {
    for (const Case &c : kCases) {
        ParamsD p = paper_params(c.mode);
        p.filter_pole = c.filter_pole;
        const dd::TruePlant plant = plant_of(p, c);
        CAPTURE(std::string(mode_name(c.mode)));
        CAPTURE(c.delay_steps);
        dd::LoopAtInput open;
        REQUIRE(dd::build_loop_at_input(p, plant, open) == "");
        const double rho_closed = dd::closed_loop_spectral_radius(p, plant);
        const double rho_reclosed = dd::spectral_radius(Eigen::MatrixXd(open.A + open.B * open.C));
        CHECK(rho_reclosed == doctest::Approx(rho_closed).epsilon(1e-12));
        CHECK(rho_closed > 0.9);  // a live loop, not a matrix of zeros
        // Opened, the loop has its own plant delay line: the plant's x no longer sees v.
        CHECK(open.B.rows() == open.layout.size);
        CHECK(open.layout.plant_inputs != open.layout.inputs);
    }
}

TEST_CASE("the transfer-function form of the loop equals its state-space model's frequency response") {
    for (const Case &c : kCases) {
        ParamsD p = paper_params(c.mode);
        p.filter_pole = c.filter_pole;
        const dd::TruePlant plant = plant_of(p, c);
        dd::InputLoopResponse response;
        REQUIRE(response.build(p, plant) == "");
        const StateSpaceResponse state_space(p, plant);
        for (double omega : {0.003, 0.05, 0.7, 3.0, 10.0, 47.0, 200.0, 0.999 * response.nyquist_rad_s()}) {
            CAPTURE(std::string(mode_name(c.mode)));
            CAPTURE(c.filter_pole);
            CAPTURE(omega);
            const dd::Mat3c transfer = response.at(omega), reference = state_space.at(omega);
            // Where the margins live (|L| up to 1e3) to 1e-9. Below, the plant's integrators make
            // |L| grow as 1 / (wT)^2, and the Hessenberg form's rounding of the yaw double
            // integrator's Jordan block at z = 1 costs the reference digits: about 1e-13 |L|
            // relative (a long double transfer-function form agrees with the double one there).
            const double norm = reference.norm();
            CAPTURE(norm);
            const double tolerance = norm <= 1e3 ? 1e-9 : 1e-12 * norm;
            CHECK((transfer - reference).norm() <= tolerance * norm);
            CHECK(norm > 1e-6);  // not a comparison of zeros
        }
    }
}

TEST_CASE("proposed mode's loop is corrected mode's with the disturbance observer's loop around it") {
    // L = (I - Q)^-1 (L_c + Q) against the nominal plant (frequency_response.hpp's derivation).
    for (double filter_pole : {0.0, 0.95}) {
        for (double order : {0, 2}) {
            ParamsD p = paper_params(Mode::Proposed);
            p.filter_pole = filter_pole;
            p.predictor_order = static_cast<int>(order);
            ParamsD c = p;
            c.mode = Mode::Corrected;
            dd::InputLoopResponse proposed, corrected;
            REQUIRE(proposed.build(p, dd::nominal_plant(p)) == "");
            REQUIRE(corrected.build(c, dd::nominal_plant(c)) == "");
            for (double omega : {0.05, 0.7, 3.0, 10.0, 47.0, 200.0}) {
                CAPTURE(filter_pole);
                CAPTURE(order);
                CAPTURE(omega);
                const dd::Mat3c Q = proposed.disturbance_loop(omega);
                const dd::Mat3c composed = (dd::Mat3c::Identity() - Q).inverse() * (corrected.at(omega) + Q);
                const dd::Mat3c direct = proposed.at(omega);
                CHECK((composed - direct).norm() <= 1e-9 * direct.norm());
                CHECK(Q.norm() > 1e-3);  // the observer's loop is there to see
            }
        }
    }
}
