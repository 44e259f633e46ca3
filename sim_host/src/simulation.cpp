#include "simulation.hpp"

#include <cmath>
#include <memory>

#include "dpc/controller.hpp"
#include "dpc/dpc.h"
#include "dpc/feedforward.hpp"
#include "dpc/heli_model.hpp"
#include "dpc/paper_config.hpp"
#include "paper_plant.hpp"
#include "paper_scenario.hpp"

namespace dpc::sim {

const char *precision_name(Precision p) { return p == Precision::Float ? "float" : "double"; }
const char *plant_name(PlantKind p) { return p == PlantKind::Discrete ? "discrete" : "continuous"; }

namespace {

using D = HeliDims<double>;
using ParamsD = ControllerParams<double, 6, 3>;

struct Telemetry {
    D::VecU dhat, dpred;
    D::VecX chi, xp;
};

/// The controller under test, behind one interface for both precisions.
class ControllerUnderTest {
public:
    virtual ~ControllerUnderTest() = default;
    virtual Status step(const D::VecX &x, const D::VecX &x_ref, const D::VecU *u_ff, D::VecU &u) = 0;
    virtual Telemetry telemetry() const = 0;
};

/// Double precision, straight through the C++ core.
class CoreController final : public ControllerUnderTest {
public:
    explicit CoreController(const ParamsD &p) : status_(ctl_.init(p)) {}
    Status init_status() const { return status_; }
    Status step(const D::VecX &x, const D::VecX &x_ref, const D::VecU *u_ff, D::VecU &u) override {
        return ctl_.step(x, x_ref, u_ff, u);
    }
    Telemetry telemetry() const override {
        const auto &t = ctl_.telemetry();
        return {t.dhat, t.dpred, t.chi, t.xp};
    }

private:
    Controller<double, 6, 3, DPC_MAX_DELAY, DPC_MAX_ORDER> ctl_;
    Status status_;
};

/// Single precision, through the C API exactly as firmware calls it.
class CApiController final : public ControllerUnderTest {
public:
    CApiController(const SimOptions &o, double model_mass_kg) {
        dpc_heli_params_t heli;
        dpc_heli_params_paper(&heli);
        heli.mass = static_cast<float>(model_mass_kg);
        heli.C_mr = static_cast<float>(o.counter_torque_N_m);
        dpc_config_t cfg;
        dpc_config_paper(&cfg);
        const int zoh = o.discretization == Discretization::ZeroOrderHold;
        status_ = static_cast<Status>(dpc_heli_model(&heli, cfg.T, zoh, cfg.A, cfg.B, cfg.Md));
        cfg.mode = static_cast<dpc_mode_t>(static_cast<int>(o.mode));
        cfg.omega0 = static_cast<float>(o.omega0_rad_s);
        cfg.predictor_order = static_cast<uint8_t>(o.predictor_order < 0 ? 255 : o.predictor_order);
        if (ok(status_)) status_ = static_cast<Status>(dpc_init(&ctl_, &cfg));
    }
    Status init_status() const { return status_; }
    Status step(const D::VecX &x, const D::VecX &x_ref, const D::VecU *u_ff, D::VecU &u) override {
        float xf[6], rf[6], ff[3], uf[3];
        for (int i = 0; i < 6; ++i) {
            xf[i] = static_cast<float>(x(i));
            rf[i] = static_cast<float>(x_ref(i));
        }
        if (u_ff != nullptr)
            for (int i = 0; i < 3; ++i) ff[i] = static_cast<float>((*u_ff)(i));
        const Status s = static_cast<Status>(dpc_step(&ctl_, xf, rf, u_ff != nullptr ? ff : nullptr, uf));
        for (int i = 0; i < 3; ++i) u(i) = static_cast<double>(uf[i]);
        return s;
    }
    Telemetry telemetry() const override {
        dpc_telemetry_t t;
        dpc_telemetry(&ctl_, &t);
        Telemetry out;
        for (int i = 0; i < 3; ++i) {
            out.dhat(i) = static_cast<double>(t.dhat[i]);
            out.dpred(i) = static_cast<double>(t.dpred[i]);
        }
        for (int i = 0; i < 6; ++i) {
            out.chi(i) = static_cast<double>(t.chi[i]);
            out.xp(i) = static_cast<double>(t.xp[i]);
        }
        return out;
    }

private:
    dpc_t ctl_;
    Status status_ = Status::Ok;
};

HeliParams<double> heli_with(double mass_kg, double counter_torque_N_m) {
    HeliParams<double> p = paper_heli_params<double>();
    p.mass = mass_kg;
    p.C_mr = counter_torque_N_m;
    return p;
}

template <typename A>
void copy_to(std::array<double, A::RowsAtCompileTime> &out, const A &v) {
    for (int i = 0; i < A::RowsAtCompileTime; ++i) out[static_cast<size_t>(i)] = v(i);
}

}  // namespace

SimResult run_simulation(const SimOptions &o) {
    SimResult r;
    r.options = o;
    ParamsD params;
    r.init_status = paper_controller_params(heli_with(o.mass_kg, o.counter_torque_N_m), o.discretization, params);
    if (!ok(r.init_status)) return r;
    params.mode = o.mode;
    params.omega0_rad_s = o.omega0_rad_s;
    params.predictor_order = o.predictor_order;
    r.delay_steps = params.delay_steps;
    r.sample_period_s = params.sample_period_s;

    std::unique_ptr<ControllerUnderTest> ctl;
    if (o.precision == Precision::Double) {
        auto c = std::make_unique<CoreController>(params);
        r.init_status = c->init_status();
        ctl = std::move(c);
    } else {
        auto c = std::make_unique<CApiController>(o, o.mass_kg);
        r.init_status = c->init_status();
        ctl = std::move(c);
    }
    if (!ok(r.init_status)) return r;

    const double plant_mass = o.plant_mass_kg > 0 ? o.plant_mass_kg : o.mass_kg;
    auto plant = std::make_unique<PaperPlant<double, DPC_MAX_DELAY>>();
    r.init_status = plant->configure(o.plant, heli_with(plant_mass, o.counter_torque_N_m), params.sample_period_s,
                                     o.discretization, params.delay_steps, PaperDisturbance<double>{params.sample_period_s});
    if (!ok(r.init_status)) return r;

    ReferenceFeedforward<double, 6, 3> ff;
    if (o.feedforward && !ff.configure(params.A, params.B)) {
        r.init_status = Status::NonFiniteConfig;
        return r;
    }
    const PaperReference<double> ref{params.sample_period_s};
    // The law acts on x_d(k+h); without prediction (mode none) on x_d(k).
    const long lead = o.mode == Mode::None ? 0 : params.delay_steps;

    r.samples.reserve(static_cast<size_t>(o.steps > 0 ? o.steps : 0));
    for (long k = 0; k < o.steps; ++k) {
        const D::VecX x = plant->state();
        const D::VecX x_ref = ref.at_sample(k + lead);
        D::VecU u_ff, u;
        if (o.feedforward) u_ff = ff.input(ref.at_sample(k + lead + 1), x_ref);
        const Status s = ctl->step(x, x_ref, o.feedforward ? &u_ff : nullptr, u);
        if (!ok(s)) {
            r.stop_status = s;
            r.stopped_at = k;
            r.stop_reason = "the controller rejected the step";
            break;
        }
        const Telemetry t = ctl->telemetry();
        Sample row;
        row.k = k;
        row.t_s = params.sample_period_s * static_cast<double>(k);
        copy_to(row.x, x);
        copy_to(row.x_d, ref.at_sample(k));
        copy_to(row.u, u);
        copy_to(row.d, plant->disturbance(k));
        copy_to(row.dhat, t.dhat);
        copy_to(row.dpred, t.dpred);
        copy_to(row.chi, t.chi);
        copy_to(row.xp, t.xp);
        r.samples.push_back(row);
        plant->advance(u);
        if (!all_finite(plant->state())) {
            r.stopped_at = k + 1;
            r.stop_reason = "the plant state is no longer finite";
            break;
        }
    }
    return r;
}

}  // namespace dpc::sim
