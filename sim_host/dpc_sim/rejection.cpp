#include "rejection.hpp"

#include <cstdio>
#include <cstring>

namespace dpc::sim {

namespace {

std::string value(const char *key, double v) {
    char buf[64];
    std::snprintf(buf, sizeof buf, "%s = %g", key, v);
    return buf;
}

/// The study's values a status stands for, or "" where it names matrices or the model.
std::string culprits(const SimResult &r) {
    const Study<double> &s = r.study;
    const bool plant = std::strcmp(r.init_stage, "plant") == 0;
    const std::string T = value("sample_period_s", s.sample_period_s);
    switch (r.init_status) {
        case Status::BadSamplePeriod: return T;
        case Status::DelayOutOfRange:
        case Status::DelayNotWhole: return value(plant ? "plant.delay_s" : "delay_s", plant ? s.plant.delay_s : s.delay_s) + ", " + T;
        case Status::OrderOutOfRange:
            return value("controller.predictor_order", s.controller.predictor_order) + ", h = " + std::to_string(r.delay_steps);
        case Status::BadOmega0: return value("controller.omega0_rad_s", s.controller.omega0_rad_s) + ", " + T;
        case Status::BadFilterPole: return value("controller.filter_pole", s.controller.filter_pole);
        case Status::NonFiniteConfig:
            if (plant) return value("plant.input_gain", s.plant.input_gain) + ", " + value("plant.servo_tau_s", s.plant.servo_tau_s);
            return "";
        default: return "";
    }
}

}  // namespace

std::string rejection_message(const SimResult &r) {
    const std::string values = culprits(r);
    return std::string("the study's ") + r.init_stage + " configuration is rejected: " + status_string(r.init_status) +
           (values.empty() ? "" : " (" + values + ")");
}

}  // namespace dpc::sim
