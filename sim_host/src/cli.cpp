#include "cli.hpp"

#include <cctype>
#include <cerrno>
#include <cmath>
#include <cstdlib>

namespace dpc::sim {

const char *const kUsage =
    "usage: dpc_sim [--controller proposed|dob-hold|corrected|classic|none] [--steps N]\n"
    "               [--precision float|double] [--feedforward] [--omega0 W] [--order R]\n"
    "               [--mass KG] [--plant discrete|continuous] --out DIR\n"
    "       dpc_sim --compare [same options, no --controller] --out DIR\n"
    "\n"
    "Runs the paper's Sec. IV scenario (T = 0.01 s, h = 30, 100 s by default) and writes\n"
    "DIR/trajectory.csv, DIR/summary.json and DIR/prediction.csv (chi, xp). --compare runs\n"
    "all five controllers into DIR/<controller>/, writes DIR/comparison.{md,csv} and the\n"
    "figures DIR/fig*.png.\n"
    "\n"
    "  --controller C     controller mode (default proposed)\n"
    "  --steps N          samples to simulate, 1..1000000 (default 10000; the run is kept in memory)\n"
    "  --precision P      float: the C API (libdpc); double: the C++ core (default float)\n"
    "  --feedforward      add u_ff(k+h) = B^+ (x_d(k+h+1) - A x_d(k+h))\n"
    "  --omega0 W         predictor pole omega0 [rad/s] (default 0.35)\n"
    "  --order R          predictor order r (default 2)\n"
    "  --mass KG          helicopter mass in model and plant [kg] (default 10)\n"
    "  --plant-mass KG    plant mass only, for a model-mismatch run [kg] (default: --mass)\n"
    "  --counter-torque N main-rotor counter torque C_mr, a known trim [N m] (default 3.8)\n"
    "  --plant K          discrete: the model of MODEL.md section 2 (default);\n"
    "                     continuous: eq. (1) by RK4 at T/10, ZOH inputs, exact delay\n"
    "  --discretization D euler (the paper's, default) or zoh, for the model and the discrete plant\n"
    "  --no-plots         --compare without the figures\n"
    "  --out DIR          output directory (created if missing)\n"
    "  --help             this text\n"
    "\n"
    "Exit status: 0 done, 1 could not write the results or plot, 2 bad command line or configuration.\n";

namespace {

/// strtod and strtol skip leading white space; a value with white space on either side is
/// rejected on both sides alike.
bool starts_like_a_number(const std::string &s) {
    return !s.empty() && !std::isspace(static_cast<unsigned char>(s.front()));
}

bool parse_double(const std::string &s, double &v) {
    if (!starts_like_a_number(s)) return false;
    char *end = nullptr;
    errno = 0;
    v = std::strtod(s.c_str(), &end);
    return errno == 0 && end == s.c_str() + s.size() && std::isfinite(v);
}

bool parse_long(const std::string &s, long lo, long hi, long &v) {
    if (!starts_like_a_number(s)) return false;
    char *end = nullptr;
    errno = 0;
    v = std::strtol(s.c_str(), &end, 10);
    return errno == 0 && end == s.c_str() + s.size() && v >= lo && v <= hi;
}

bool parse_mode(const std::string &s, Mode &m) {
    for (int i = 0; i <= 4; ++i) {
        if (s == mode_name(static_cast<Mode>(i))) {
            m = static_cast<Mode>(i);
            return true;
        }
    }
    return false;
}

}  // namespace

std::string parse_cli(const std::vector<std::string> &args, CliOptions &out) {
    bool have_controller = false;
    for (size_t i = 0; i < args.size(); ++i) {
        const std::string &flag = args[i];
        auto value = [&](std::string &v) -> bool {
            if (i + 1 >= args.size()) return false;
            v = args[++i];
            return true;
        };
        std::string v;
        double number = 0;
        long integer = 0;
        if (flag == "--help" || flag == "-h") {
            out.help = true;
        } else if (flag == "--compare") {
            out.compare = true;
        } else if (flag == "--feedforward") {
            out.sim.feedforward = true;
        } else if (flag == "--no-plots") {
            out.plots = false;
        } else if (flag == "--controller") {
            if (!value(v) || !parse_mode(v, out.sim.mode))
                return "--controller needs one of proposed, dob-hold, corrected, classic, none";
            have_controller = true;
        } else if (flag == "--steps") {
            if (!value(v) || !parse_long(v, 1, 1000000L, integer)) return "--steps needs an integer in 1..1000000";
            out.sim.steps = integer;
        } else if (flag == "--precision") {
            if (!value(v) || (v != "float" && v != "double")) return "--precision needs float or double";
            out.sim.precision = v == "float" ? Precision::Float : Precision::Double;
        } else if (flag == "--omega0") {
            if (!value(v) || !parse_double(v, number) || !(number > 0))
                return "--omega0 needs a positive number [rad/s]";
            out.sim.omega0_rad_s = number;
        } else if (flag == "--order") {
            if (!value(v) || !parse_long(v, 0, 255, integer)) return "--order needs an integer in 0..255";
            out.sim.predictor_order = static_cast<int>(integer);
        } else if (flag == "--mass") {
            if (!value(v) || !parse_double(v, number) || !(number > 0)) return "--mass needs a positive number [kg]";
            out.sim.mass_kg = number;
        } else if (flag == "--plant-mass") {
            if (!value(v) || !parse_double(v, number) || !(number > 0))
                return "--plant-mass needs a positive number [kg]";
            out.sim.plant_mass_kg = number;
        } else if (flag == "--counter-torque") {
            if (!value(v) || !parse_double(v, number)) return "--counter-torque needs a finite number [N m]";
            out.sim.counter_torque_N_m = number;
        } else if (flag == "--plant") {
            if (!value(v) || (v != "discrete" && v != "continuous")) return "--plant needs discrete or continuous";
            out.sim.plant = v == "discrete" ? PlantKind::Discrete : PlantKind::Continuous;
        } else if (flag == "--discretization") {
            if (!value(v) || (v != "euler" && v != "zoh")) return "--discretization needs euler or zoh";
            out.sim.discretization = v == "euler" ? Discretization::Euler : Discretization::ZeroOrderHold;
        } else if (flag == "--out") {
            if (!value(v) || v.empty()) return "--out needs a directory";
            out.out_dir = v;
        } else {
            return "unknown argument '" + flag + "' (see --help)";
        }
    }
    if (out.help) return "";
    if (out.compare && have_controller) return "--compare runs every controller; drop --controller";
    if (out.out_dir.empty()) return "--out DIR is required (see --help)";
    return "";
}

}  // namespace dpc::sim
