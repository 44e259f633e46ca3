#include "simulation.hpp"

#include <cmath>
#include <memory>

#include "dpc/controller.hpp"
#include "dpc/dpc.h"
#include "sim/plant/measurement_noise.hpp"
#include "sim/study_controller.hpp"
#include "sim/study_plant.hpp"

namespace dpc::sim {

const char *precision_name(Precision p) { return p == Precision::Float ? "float" : "double"; }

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
    virtual Status init_status() const = 0;
    virtual Status step(const D::VecX &x, const D::VecX &x_ref, const D::VecU *u_ff, D::VecU &u) = 0;
    /// A sample without measurement, bridged by the controller's model.
    virtual Status step_dropout(const D::VecX &x_ref, const D::VecU *u_ff, D::VecU &u) = 0;
    virtual Telemetry telemetry() const = 0;
    /// Another design from the next step on, the histories kept (dpc_switch_config).
    virtual Status switch_to(const Study<double> &design) = 0;
};

/// Double precision, straight through the C++ core.
class CoreController final : public ControllerUnderTest {
public:
    explicit CoreController(const Study<double> &s) {
        ParamsD p;
        status_ = study_controller_params<double>(s, p);
        if (ok(status_)) status_ = ctl_.init(p);
    }
    Status init_status() const override { return status_; }
    Status step(const D::VecX &x, const D::VecX &x_ref, const D::VecU *u_ff, D::VecU &u) override {
        return ctl_.step(x, x_ref, u_ff, u);
    }
    Status step_dropout(const D::VecX &x_ref, const D::VecU *u_ff, D::VecU &u) override {
        return ctl_.step_dropout(x_ref, u_ff, u);
    }
    Telemetry telemetry() const override {
        const auto &t = ctl_.telemetry();
        return {t.dhat, t.dpred, t.chi, t.xp};
    }
    Status switch_to(const Study<double> &design) override {
        ParamsD p;
        const Status derived = study_controller_params<double>(design, p);
        return ok(derived) ? ctl_.switch_config(p) : derived;
    }

private:
    Controller<double, 6, 3, DPC_MAX_DELAY, DPC_MAX_ORDER> ctl_;
    Status status_;
};

/// Single precision, through the C API exactly as firmware calls it.
class CApiController final : public ControllerUnderTest {
public:
    explicit CApiController(const Study<double> &s) {
        dpc_config_t cfg;
        status_ = study_controller_config(s, cfg);
        if (ok(status_)) status_ = static_cast<Status>(dpc_init(&ctl_, &cfg));
    }
    Status init_status() const override { return status_; }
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
    Status step_dropout(const D::VecX &x_ref, const D::VecU *u_ff, D::VecU &u) override {
        float rf[6], ff[3], uf[3];
        for (int i = 0; i < 6; ++i) rf[i] = static_cast<float>(x_ref(i));
        if (u_ff != nullptr)
            for (int i = 0; i < 3; ++i) ff[i] = static_cast<float>((*u_ff)(i));
        const Status s = static_cast<Status>(dpc_step_dropout(&ctl_, rf, u_ff != nullptr ? ff : nullptr, uf));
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
    Status switch_to(const Study<double> &design) override {
        dpc_config_t cfg;
        const Status derived = study_controller_config(design, cfg);
        return ok(derived) ? static_cast<Status>(dpc_switch_config(&ctl_, &cfg)) : derived;
    }

private:
    dpc_t ctl_;
    Status status_ = Status::Ok;
};

template <typename A>
void copy_to(std::array<double, A::RowsAtCompileTime> &out, const A &v) {
    for (int i = 0; i < A::RowsAtCompileTime; ++i) out[static_cast<size_t>(i)] = v(i);
}

std::unique_ptr<ControllerUnderTest> make_controller(const Study<double> &s, Precision precision) {
    if (precision == Precision::Double) return std::make_unique<CoreController>(s);
    return std::make_unique<CApiController>(s);
}

/// The loop's feedforward u_ff(k+h) = B^+ (x_d(k+h+1) - A x_d(k+h)) on the model of `s`, if it asks for one.
Status configure_feedforward(const Study<double> &s, ReferenceFeedforward<double, 6, 3> &ff) {
    if (!s.controller.feedforward) return Status::Ok;
    ParamsD model;
    const Status st = study_controller_params<double>(s, model);
    if (!ok(st)) return st;
    return ff.configure(model.A, model.B) ? Status::Ok : Status::NonFiniteConfig;
}

}  // namespace

SimResult run_simulation(const Study<double> &s, Precision precision, const DesignSchedule &schedule) {
    std::vector<Sample> samples;
    samples.reserve(static_cast<size_t>(s.steps > 0 ? s.steps : 0));
    SimResult r = simulate(s, precision, [&samples](const Sample &row) {
        samples.push_back(row);
        return true;
    }, schedule);
    r.samples = std::move(samples);
    return r;
}

SimResult simulate(const Study<double> &s, Precision precision, const SampleSink &sink, const DesignSchedule &schedule) {
    SimResult r;
    r.study = s;
    r.precision = precision;
    r.init_stage = "controller";
    r.init_status = study_delay_steps<double>(s, r.delay_steps);
    if (!ok(r.init_status)) return r;

    const std::unique_ptr<ControllerUnderTest> ctl = make_controller(s, precision);
    r.init_status = ctl->init_status();
    if (!ok(r.init_status)) return r;

    r.init_stage = "plant";
    auto plant = std::make_unique<StudyPlant<double, DPC_MAX_DELAY>>();
    r.init_status = plant->configure(s);
    if (!ok(r.init_status)) return r;

    r.init_stage = "feedforward";
    ReferenceFeedforward<double, 6, 3> ff;
    r.init_status = configure_feedforward(s, ff);
    if (!ok(r.init_status)) return r;
    r.init_stage = "measurement";
    MeasurementNoise<double> noise;
    if (!noise.configure(s.measurement.noise_angle_rad, s.measurement.noise_rate_rad_s, s.measurement.noise_seed)) {
        r.init_status = Status::NonFiniteConfig;
        return r;
    }
    const bool noisy = s.measurement.noise_angle_rad > 0 || s.measurement.noise_rate_rad_s > 0;
    r.init_stage = "";
    const Reference<double> ref(s.reference, s.sample_period_s);
    const long lead = reference_lead(s.controller.mode, r.delay_steps);

    D::VecX last_measured = D::VecX::Zero();
    const ControllerSettings<double> *settings = &s.controller;  // the design running: the study's, then the schedule's
    size_t next_switch = 0;
    for (long k = 0; k < s.steps; ++k) {
        if (next_switch < schedule.size() && schedule[next_switch].sample == k) {
            const Study<double> &design = schedule[next_switch++].design;
            Status st = ctl->switch_to(design);
            if (ok(st)) st = configure_feedforward(design, ff);
            if (!ok(st)) {
                r.stop_status = st;
                r.stopped_at = k;
                r.stop_reason = "the scheduled design switch was refused";
                break;
            }
            settings = &design.controller;
        }
        const D::VecX x = plant->state();
        const bool dropped = s.measurement.dropped(k);
        // the noise stream advances at every sample, measured or not, so that a gap does
        // not shift the numbers of the samples after it
        const D::VecX measured = noisy ? noise.measure(x) : x;
        if (!dropped) last_measured = measured;
        const D::VecX x_ref = ref.at_sample(k + lead);
        D::VecU u_ff, u;
        if (settings->feedforward) u_ff = ff.input(ref.at_sample(k + lead + 1), x_ref);
        const D::VecU *ff_used = settings->feedforward ? &u_ff : nullptr;
        const Status st = !dropped ? ctl->step(measured, x_ref, ff_used, u)
                          : s.measurement.dropout_handling == DropoutHandling::HoldLast
                              ? ctl->step(last_measured, x_ref, ff_used, u)
                              : ctl->step_dropout(x_ref, ff_used, u);
        if (st == Status::DropoutLimit) {
            ++r.dropout_rejections;  // the loop applies the safe command and carries on
        } else if (!ok(st)) {
            r.stop_status = st;
            r.stopped_at = k;
            r.stop_reason = "the controller rejected the step";
            break;
        }
        const Telemetry t = ctl->telemetry();
        Sample row;
        row.k = k;
        row.t_s = s.sample_period_s * static_cast<double>(k);
        copy_to(row.x, x);
        copy_to(row.x_d, ref.at_sample(k));
        copy_to(row.u, u);
        copy_to(row.d, plant->disturbance(k));
        copy_to(row.dhat, t.dhat);
        copy_to(row.dpred, t.dpred);
        copy_to(row.chi, t.chi);
        copy_to(row.xp, t.xp);
        if (!sink(row)) {
            r.stopped_at = k + 1;
            r.stop_reason = "the run's observer ended it";
            break;
        }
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
