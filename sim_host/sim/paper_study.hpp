// The paper's Sec. IV study (MODEL.md section 5) as a Study: the built-in default of every
// tool, and what sim_host/scenarios/paper.json spells out. The controller's settings come
// from the core's paper_config.hpp (their one home, shared with dpc_config_paper()); the
// scenario's reference and disturbance are defined here.
#pragma once

#include "dpc/paper_config.hpp"
#include "sim/study.hpp"
#include "sim/units.hpp"

namespace dpc::sim {

/// Into r: x_d(k) = [p_d; dp_d/dt], p_d = [5 sin(pi f t), 10 sin(2 pi f t), 10] deg, f = 1/20 Hz.
template <typename Scalar>
void paper_reference(ReferenceSignals<Scalar> &r) {
    const Scalar deg = Scalar(kPi) / Scalar(180);
    const Scalar f_Hz = Scalar(1) / Scalar(20);
    r = ReferenceSignals<Scalar>{};
    SignalTerm<Scalar> roll, pitch, yaw;
    roll.kind = pitch.kind = TermKind::Sine;
    roll.value = Scalar(5) * deg;
    roll.frequency = f_Hz / Scalar(2);  // sin(pi f t) = sin(2 pi (f/2) t)
    pitch.value = Scalar(10) * deg;
    pitch.frequency = f_Hz;
    yaw.kind = TermKind::Constant;
    yaw.value = Scalar(10) * deg;
    r.angle[0].add(roll);
    r.angle[1].add(pitch);
    r.angle[2].add(yaw);
}

/// Into d: d(k) = 0.01 sin(0.001 pi k) [1 1 1]^T in input units, a sinusoid defined per sample.
template <typename Scalar>
void paper_disturbance(DisturbanceSignals<Scalar> &d) {
    SignalTerm<Scalar> wave;
    wave.kind = TermKind::Sine;
    wave.value = Scalar(0.01);
    wave.frequency = Scalar(0.001) / Scalar(2);  // sin(0.001 pi k) = sin(2 pi (0.0005) k)
    wave.per_sample = true;
    for (Signal<Scalar> &channel : d.channel) {
        channel = Signal<Scalar>{};
        channel.add(wave);
    }
}

template <typename Scalar>
Study<Scalar> paper_study() {
    using S = PaperSettings<Scalar>;
    Study<Scalar> s;
    s.sample_period_s = S::sample_period_s;
    s.delay_s = S::delay_s;
    s.model = paper_heli_params<Scalar>();
    s.discretization = Discretization::Euler;
    ControllerParams<Scalar, 6, 3> paper;
    paper_controller_choices(paper);
    s.controller.mode = paper.mode;
    s.controller.K = paper.K;
    s.controller.L = paper.L;
    s.controller.predictor_order = paper.predictor_order;
    s.controller.omega0_rad_s = paper.omega0_rad_s;
    s.controller.u_min = paper.u_min;
    s.controller.u_max = paper.u_max;
    s.controller.max_dropouts = paper.max_dropouts;
    s.controller.filter_pole = paper.filter_pole;
    s.plant.kind = PlantKind::Discrete;
    s.plant.heli = s.model;
    s.plant.delay_s = s.delay_s;
    s.plant.discretization = s.discretization;
    paper_reference(s.reference);  // in place: the signals are a few KiB, kept off the stack
    paper_disturbance(s.disturbance);
    s.steps = 10000;
    return s;
}

}  // namespace dpc::sim
