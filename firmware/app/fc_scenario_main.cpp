// The paper study through the flight-control loop: the same source is the host stub
// program (hal/host, options from the command line) and the target image (hal/mps2,
// options fixed at build time by the FC_* definitions below). The study (sim/paper_study.hpp)
// is the one source of the controller's configuration, the simulated airframe and the
// reference; the options override its mode, length and plant kind. Built with
// FC_DESIGN_HEADER (a header dpc_design wrote), the controller is that header's
// configuration instead, flying the study's airframe and reference. Built with FC_TIMED
// (mps2 only), TIMER0 starts each period instead of the loop running as fast as it can
// (firmware/timed/fc_timed.h), and the deadline monitor's figures follow the summary.
#include <cstdlib>
#include <cstring>

#include "dpc/dpc.h"
#include "dpc/mode.hpp"
#include "fc_loop.h"
#include "hal/fmt.h"
#include "hal/hal.h"
#include "hal_sim/airframe.hpp"
#include "sim/paper_study.hpp"
#include "sim/study_controller.hpp"
#if defined(FC_DESIGN_HEADER)
#include FC_DESIGN_HEADER
#endif
#if defined(FC_TIMED)
#include "fc_timed.h"
#endif

#ifndef FC_MODE
#define FC_MODE DPC_MODE_PROPOSED
#endif
#ifndef FC_STEPS
#define FC_STEPS 10000
#endif
#ifndef FC_LOG_ROWS
#define FC_LOG_ROWS 0
#endif
#ifndef FC_PLANT_CONTINUOUS
#define FC_PLANT_CONTINUOUS 0
#endif
#ifndef FC_INJECT_NAN_AT
#define FC_INJECT_NAN_AT FC_NO_FAULT_INJECTION
#endif
#ifndef FC_DROP_STATES_AT
#define FC_DROP_STATES_AT 0
#endif
#ifndef FC_DROP_STATES
#define FC_DROP_STATES 0
#endif
#ifndef FC_BURN_AT
#define FC_BURN_AT FC_NO_FAULT_INJECTION
#endif
#ifndef FC_BURN_INSTRUCTIONS
#define FC_BURN_INSTRUCTIONS 0
#endif
#ifndef DPC_BOARD_NAME
#define DPC_BOARD_NAME "host"
#endif

namespace {

constexpr int kExitBadSetup = 2;

struct Scenario {
    int mode = FC_MODE;
    uint32_t steps = FC_STEPS;
    int log_rows = FC_LOG_ROWS;
    bool continuous_plant = FC_PLANT_CONTINUOUS;
    uint32_t inject_nan_at = FC_INJECT_NAN_AT;
    uint32_t drop_states_at = FC_DROP_STATES_AT; ///< first sample of a sensor dropout
    uint32_t drop_states = FC_DROP_STATES;       ///< its length in samples (0: none)
};

#if defined(FC_HOST)
/// One option that takes a value; false for an unknown option or a bad value.
bool parse_valued(const char *name, const char *value, Scenario &s) {
    if (std::strcmp(name, "--mode") == 0) {
        s.mode = -1;
        for (int m = 0; dpc::is_valid_mode(m); ++m)
            if (std::strcmp(value, dpc_mode_str(static_cast<dpc_mode_t>(m))) == 0) s.mode = m;
        return s.mode >= 0;
    }
    if (std::strcmp(name, "--steps") == 0) {
        s.steps = static_cast<uint32_t>(std::strtoul(value, nullptr, 10));
        return true;
    }
    if (std::strcmp(name, "--plant") == 0) {
        s.continuous_plant = std::strcmp(value, "continuous") == 0;
        return s.continuous_plant || std::strcmp(value, "discrete") == 0;
    }
    if (std::strcmp(name, "--inject-nan-at") == 0) {
        s.inject_nan_at = static_cast<uint32_t>(std::strtoul(value, nullptr, 10));
        return true;
    }
    return false;
}

/// Host only: --mode M --steps N --rows --plant discrete|continuous --inject-nan-at K.
bool parse(int argc, char **argv, Scenario &s) {
    for (int i = 1; i < argc; ++i) {
        if (std::strcmp(argv[i], "--rows") == 0) {
            s.log_rows = 1;
            continue;
        }
        if (i + 1 >= argc || !parse_valued(argv[i], argv[i + 1], s)) return false;
        ++i;
    }
    return true;
}
#endif

void log_banner(const Scenario &s) {
    char line[160];
    fmt_t f;
    fmt_init(&f, line, sizeof line);
    fmt_str(&f, "fc_scenario board=");
    fmt_str(&f, DPC_BOARD_NAME);
    fmt_str(&f, " mode=");
    fmt_str(&f, dpc_mode_str(static_cast<dpc_mode_t>(s.mode)));
    fmt_str(&f, " plant=");
    fmt_str(&f, s.continuous_plant ? "continuous" : "discrete");
    fmt_str(&f, " steps=");
    fmt_u32(&f, s.steps);
    fmt_str(&f, " sizeof(dpc_t)=");
    fmt_u32(&f, static_cast<uint32_t>(sizeof(dpc_t)));
    hal_log(line);
}

#if defined(FC_TIMED)
void log_timed_banner(const fc_timed_options_t &t) {
    char line[200];
    fmt_t f;
    fmt_init(&f, line, sizeof line);
    fmt_str(&f, "timed: TIMER0 at 100 Hz of a ");
    fmt_u32(&f, t.clock_mhz);
    fmt_str(&f, " MHz core, period ");
    fmt_u32(&f, t.clock_mhz * 10000u);
    fmt_str(&f, " instructions (-icount shift=0: 1 instruction = 1 ns virtual = 1 cycle of that core)");
    hal_log(line);
    if (t.burn_at == FC_NO_FAULT_INJECTION) return;
    fmt_init(&f, line, sizeof line);
    fmt_str(&f, "timed: injected overrun: the period of k=");
    fmt_u32(&f, t.burn_at);
    fmt_str(&f, " burns ");
    fmt_u32(&f, t.burn_instructions);
    fmt_str(&f, " instructions before its step");
    hal_log(line);
}
#endif

dpc_t g_controller;  // static storage: the firmware owns it, the library never allocates
// Static: a few KiB, off the stack. Its construction cannot throw on the target (built
// without exceptions); on the host, running out of memory before main() may end the run.
dpc::sim::Study<float> g_study = dpc::sim::paper_study<float>();  // NOLINT(cert-err58-cpp)

void study_reference(void *study, uint32_t k, float x_d[6]) {
    const dpc::sim::Study<float> &s = *static_cast<const dpc::sim::Study<float> *>(study);
    const Eigen::Matrix<float, 6, 1> v =
        dpc::sim::Reference<float>(s.reference, s.sample_period_s).at_sample(static_cast<long>(k));
    for (int i = 0; i < 6; ++i) x_d[i] = v(i);
}

}  // namespace

int main(int argc, char **argv) {
    Scenario s;
#if defined(FC_HOST)
    if (!parse(argc, argv, s)) {
        hal_log("usage: fc_scenario_host [--mode M] [--steps N] [--rows] [--plant discrete|continuous] "
                "[--inject-nan-at K]");
        return kExitBadSetup;
    }
#else
    (void)argc;
    (void)argv;
#endif
    log_banner(s);
    g_study.controller.mode = static_cast<dpc::Mode>(s.mode);
    g_study.plant.kind = s.continuous_plant ? dpc::sim::PlantKind::Continuous : dpc::sim::PlantKind::Discrete;
    g_study.steps = static_cast<long>(s.steps);
    dpc_config_t cfg;
    uint16_t lead = 0;
    if (!dpc::ok(dpc::sim::study_controller_config(g_study, cfg))) {
        hal_log("the study's controller configuration is invalid");
        return kExitBadSetup;
    }
#if defined(FC_DESIGN_HEADER)
    cfg = dpc_design_config;
    hal_log("controller: dpc_design_config of " FC_DESIGN_HEADER);
#endif
    if (dpc_reference_lead(cfg.mode, cfg.delay_steps, &lead) != DPC_OK) {
        hal_log("the study's controller configuration is invalid");
        return kExitBadSetup;
    }
    if (hal_sim_airframe_init(g_study) != 0) {
        hal_log("hal_sim_airframe_init failed");
        return kExitBadSetup;
    }
    const dpc_status_t init = dpc_init(&g_controller, &cfg);
    if (init != DPC_OK) {
        hal_log(dpc_status_str(init));
        return kExitBadSetup;
    }
    hal_sim_airframe_drop_states(s.drop_states_at, s.drop_states);
    const fc_loop_options_t options = {s.steps, study_reference, &g_study, lead, s.log_rows, s.inject_nan_at};
    fc_loop_stats_t stats;
#if defined(FC_TIMED)
    const fc_timed_options_t timed = {FC_CORE_CLOCK_MHZ, FC_BURN_AT, FC_BURN_INSTRUCTIONS};
    log_timed_banner(timed);
    fc_deadline_t monitor;
    fc_timed_run(&g_controller, &options, &timed, &stats, &monitor);
    fc_loop_report(&stats);
    fc_deadline_report(&monitor, hal_cycle_unit(), timed.clock_mhz);
    if (stats.rejected == 0 && monitor.overruns != 0) return FC_EXIT_OVERRUN;
#else
    fc_loop_run(&g_controller, &options, &stats);
    fc_loop_report(&stats);
#endif
    return stats.rejected == 0 ? 0 : FC_EXIT_REJECTED;
}
