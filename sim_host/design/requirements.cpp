#include "requirements.hpp"

#include <sstream>

namespace dpc::design {

std::string OffNominal::name() const {
    std::ostringstream s;
    if (kind == Delay) s << "delay h" << (value >= 0 ? "+" : "") << value;
    if (kind == Mass) s << "mass " << value << " kg";
    if (kind == Gain) s << "input gain " << value;
    return s.str();
}

TruePlant OffNominal::plant(const Design &design, const PlantFamily &family) const {
    if (kind == Delay) return plant_with_delay(design, design.delay_steps + value);
    if (kind == Mass) return plant_with_mass(design, family, value);
    return plant_with_gain(design, value);
}

std::vector<Corner> required_corners(const Requirements &r) {
    std::vector<Corner> corners = {{"nominal", {OffNominal::Gain, 1.0}}};
    for (const OffNominal &k : {OffNominal{OffNominal::Delay, r.delay_lo}, OffNominal{OffNominal::Delay, r.delay_hi},
                                OffNominal{OffNominal::Mass, r.mass_lo_kg}, OffNominal{OffNominal::Mass, r.mass_hi_kg},
                                OffNominal{OffNominal::Gain, r.gain_lo}, OffNominal{OffNominal::Gain, r.gain_hi}})
        corners.push_back({k.name(), k});
    return corners;
}

}  // namespace dpc::design
