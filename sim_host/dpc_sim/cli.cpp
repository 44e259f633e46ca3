#include "cli.hpp"

#include <cctype>
#include <cerrno>
#include <climits>
#include <cmath>
#include <cstdlib>
#include <functional>
#include <optional>

#include "sim/evaluation.hpp"
#include "sim/mode_names.hpp"
#include "sim/paper_study.hpp"
#include "whole_number.hpp"

namespace dpc::sim {

namespace {

/// The help text up to the mode list of --controller, and after it.
const char *const kUsageHead =
    "usage: dpc_sim [--config FILE.json] [study flags] [--precision float|double] --out DIR\n"
    "       dpc_sim --compare [same options, no --controller] --out DIR\n"
    "       dpc_sim --list-modes\n"
    "\n"
    "Runs a study: by default the paper's Sec. IV scenario (T = 0.01 s, h = 30, 100 s), or\n"
    "the scenario file given by --config, with the study flags below overriding its fields.\n"
    "Writes DIR/trajectory.csv, DIR/summary.json, DIR/prediction.csv (chi, xp) and\n"
    "DIR/study.json (the study as run: dpc_sim --config DIR/study.json reruns it). --compare\n"
    "runs all five controllers into DIR/<controller>/, writes DIR/comparison.{md,csv} and the\n"
    "figures DIR/fig*.png.\n"
    "\n"
    "  --config FILE      study file (JSON, see docs/studies.md); read first, the\n"
    "                     other flags override it wherever they stand\n"
    "  --controller C     controller mode: ";
const char *const kUsageTail =
    "\n"
    "  --steps N          samples to simulate, 1..1000000 (the run is kept in memory)\n"
    "  --precision P      float: the C API (libdpc); double: the C++ core (default float)\n"
    "  --feedforward      add u_ff(k+h) = B^+ (x_d(k+h+1) - A x_d(k+h))\n"
    "  --omega0 W         predictor pole omega0 [rad/s]\n"
    "  --order R          predictor order r\n"
    "  --filter-pole P    robustness filter on the prediction correction, 0 <= P < 1 (0: the paper's)\n"
    "  --delay S          input delay [s] of controller (h_c) and plant together\n"
    "  --mass KG          helicopter mass in model and plant [kg]\n"
    "  --counter-torque N main-rotor counter torque C_mr, a known trim, in model and plant [N m]\n"
    "  --discretization D euler (the paper's) or zoh, for the model and the discrete plant\n"
    "  --plant K          discrete: the model of MODEL.md section 2;\n"
    "                     continuous: eq. (1) by RK4 at T/10, ZOH inputs, exact delay;\n"
    "                     nonlinear: rigid body (gyroscopic coupling, ZYX Euler kinematics), RK4\n"
    "  --plant-mass KG    plant mass only, for a model-mismatch run [kg]\n"
    "  --plant-delay S    the plant's true input delay only [s]; a fraction of a sample is\n"
    "                     a blend of two inputs (discrete) or exact (continuous)\n"
    "  --plant-input-gain G  factor on the plant's input matrix only (actuator effectiveness)\n"
    "  --servo-tau S      first-order actuator lag of the plant [s], unmodelled by the controller\n"
    "  --noise-angle DEG  white Gaussian noise on the measured angles (std, deg); the figures\n"
    "                     are computed on the true state\n"
    "  --noise-rate DEG_S white Gaussian noise on the measured rates (std, deg/s)\n"
    "  --seed N           the noise's seed (default 1)\n"
    "  --dropout K:G[,K:G...]  no measurement for G samples from sample K (up to 16 gaps)\n"
    "  --dropout-handling H    bridge: dpc_step_dropout, the controller's model (default);\n"
    "                     hold: the last measurement repeated to dpc_step (the naive way)\n"
    "  --no-plots         --compare without the figures\n"
    "  --out DIR          output directory (created if missing)\n"
    "  --list-modes       print the controller modes, one per line, and exit\n"
    "  --help             this text\n"
    "\n"
    "Flags apply in this order, whatever their position: --config; then the flags that set\n"
    "model and plant together (--delay, --mass, --counter-torque, --discretization); then\n"
    "the plant-only flags; then the controller's and --steps.\n"
    "\n"
    "Exit status: 0 done, 1 could not write the results or plot, 2 bad command line, study\n"
    "file or configuration.\n";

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
    long long whole = 0;
    if (!parse_whole_number(s, lo, hi, whole)) return false;
    v = static_cast<long>(whole);
    return true;
}

/// "K:G[,K:G...]" into gaps.
bool parse_gaps(const std::string &text, MeasurementSettings<double> &gaps) {
    gaps.gap_count = 0;
    size_t start = 0;
    while (start <= text.size()) {
        const size_t comma = text.find(',', start);
        const std::string item = text.substr(start, comma == std::string::npos ? std::string::npos : comma - start);
        const size_t colon = item.find(':');
        long k = 0, g = 0;
        if (colon == std::string::npos || gaps.gap_count >= MeasurementSettings<double>::kMaxGaps ||
            !parse_long(item.substr(0, colon), 0, 1000000L, k) || !parse_long(item.substr(colon + 1), 1, 1000000L, g))
            return false;
        gaps.gap_start[gaps.gap_count] = k;
        gaps.gap_length[gaps.gap_count] = g;
        ++gaps.gap_count;
        if (comma == std::string::npos) return true;
        start = comma + 1;
    }
    return false;
}

/// The study flags, applied in their groups' order (see usage()).
enum class Group { ModelAndPlant, PlantOnly, Controller, Measurement };
struct Override {
    Group group;
    std::function<void(Study<double> &)> apply;
};

}  // namespace

std::string usage() { return kUsageHead + mode_list() + kUsageTail; }

std::string parse_cli(const std::vector<std::string> &args, CliOptions &out) {
    bool have_controller = false;
    std::optional<std::string> config;
    std::vector<Override> overrides;
    auto later = [&](Group g, std::function<void(Study<double> &)> f) { overrides.push_back({g, std::move(f)}); };
    for (size_t i = 0; i < args.size(); ++i) {
        const std::string &flag = args[i];
        bool given = false;  // the flag's value was on the command line
        auto value = [&](std::string &v) -> bool {
            if (i + 1 >= args.size()) return false;
            v = args[++i];
            given = true;
            return true;
        };
        std::string v;
        // A refused value: the flag, what it takes, and what it got.
        auto needs = [&](const std::string &what) {
            return flag + " needs " + what + (given ? ", got '" + v + "'" : ", got no value");
        };
        double number = 0;
        long integer = 0;
        if (flag == "--help" || flag == "-h") {
            out.help = true;
        } else if (flag == "--list-modes") {
            out.list_modes = true;
        } else if (flag == "--compare") {
            out.compare = true;
        } else if (flag == "--no-plots") {
            out.plots = false;
        } else if (flag == "--config") {
            if (!value(v) || v.empty()) return needs("a study file (JSON)");
            if (config) return "--config given twice: '" + *config + "' and '" + v + "'";
            config = v;
        } else if (flag == "--feedforward") {
            later(Group::Controller, [](Study<double> &s) { s.controller.feedforward = true; });
        } else if (flag == "--controller") {
            Mode m;
            if (!value(v) || !mode_from_name(v, m)) return needs("one of " + mode_list());
            have_controller = true;
            later(Group::Controller, [m](Study<double> &s) { s.controller.mode = m; });
        } else if (flag == "--steps") {
            if (!value(v) || !parse_long(v, 1, 1000000L, integer)) return needs("an integer in 1..1000000");
            later(Group::Controller, [integer](Study<double> &s) { s.steps = integer; });
        } else if (flag == "--precision") {
            if (!value(v) || (v != "float" && v != "double")) return needs("float or double");
            out.precision = v == "float" ? Precision::Float : Precision::Double;
        } else if (flag == "--omega0") {
            if (!value(v) || !parse_double(v, number) || !(number > 0))
                return needs("a positive number [rad/s]");
            later(Group::Controller, [number](Study<double> &s) { s.controller.omega0_rad_s = number; });
        } else if (flag == "--order") {
            if (!value(v) || !parse_long(v, 0, 255, integer)) return needs("an integer in 0..255");
            later(Group::Controller, [integer](Study<double> &s) { s.controller.predictor_order = static_cast<int>(integer); });
        } else if (flag == "--filter-pole") {
            if (!value(v) || !parse_double(v, number) || !(number >= 0 && number < 1))
                return needs("a pole p with 0 <= p < 1");
            later(Group::Controller, [number](Study<double> &s) { s.controller.filter_pole = number; });
        } else if (flag == "--delay") {
            if (!value(v) || !parse_double(v, number) || !(number > 0)) return needs("a positive number [s]");
            later(Group::ModelAndPlant, [number](Study<double> &s) { s.delay_s = s.plant.delay_s = number; });
        } else if (flag == "--mass") {
            if (!value(v) || !parse_double(v, number) || !(number > 0)) return needs("a positive number [kg]");
            later(Group::ModelAndPlant, [number](Study<double> &s) { s.model.mass = s.plant.heli.mass = number; });
        } else if (flag == "--counter-torque") {
            if (!value(v) || !parse_double(v, number)) return needs("a finite number [N m]");
            later(Group::ModelAndPlant, [number](Study<double> &s) { s.model.C_mr = s.plant.heli.C_mr = number; });
        } else if (flag == "--discretization") {
            if (!value(v) || (v != "euler" && v != "zoh")) return needs("euler or zoh");
            const Discretization d = v == "euler" ? Discretization::Euler : Discretization::ZeroOrderHold;
            later(Group::ModelAndPlant, [d](Study<double> &s) { s.discretization = s.plant.discretization = d; });
        } else if (flag == "--plant") {
            const PlantKind *kind = nullptr;
            if (value(v))
                for (const PlantKind &k : kPlantKinds)
                    if (v == plant_kind_name(k)) kind = &k;
            if (kind == nullptr) return needs("discrete, continuous or nonlinear");
            const PlantKind k = *kind;
            later(Group::PlantOnly, [k](Study<double> &s) { s.plant.kind = k; });
        } else if (flag == "--plant-mass") {
            if (!value(v) || !parse_double(v, number) || !(number > 0))
                return needs("a positive number [kg]");
            later(Group::PlantOnly, [number](Study<double> &s) { s.plant.heli.mass = number; });
        } else if (flag == "--plant-delay") {
            if (!value(v) || !parse_double(v, number) || !(number >= 0))
                return needs("a number >= 0 [s]");
            later(Group::PlantOnly, [number](Study<double> &s) { s.plant.delay_s = number; });
        } else if (flag == "--plant-input-gain") {
            if (!value(v) || !parse_double(v, number) || !(number > 0))
                return needs("a positive number");
            later(Group::PlantOnly, [number](Study<double> &s) { s.plant.input_gain = number; });
        } else if (flag == "--servo-tau") {
            if (!value(v) || !parse_double(v, number) || !(number >= 0))
                return needs("a time constant >= 0 [s]");
            later(Group::PlantOnly, [number](Study<double> &s) { s.plant.servo_tau_s = number; });
        } else if (flag == "--noise-angle") {
            if (!value(v) || !parse_double(v, number) || !(number >= 0))
                return needs("a standard deviation >= 0 [deg]");
            later(Group::Measurement, [number](Study<double> &s) { s.measurement.noise_angle_rad = number * kRadPerDeg; });
        } else if (flag == "--noise-rate") {
            if (!value(v) || !parse_double(v, number) || !(number >= 0))
                return needs("a standard deviation >= 0 [deg/s]");
            later(Group::Measurement, [number](Study<double> &s) { s.measurement.noise_rate_rad_s = number * kRadPerDeg; });
        } else if (flag == "--seed") {
            if (!value(v) || !parse_long(v, 0, LONG_MAX, integer)) return needs("an integer >= 0");
            later(Group::Measurement, [integer](Study<double> &s) { s.measurement.noise_seed = static_cast<std::uint64_t>(integer); });
        } else if (flag == "--dropout") {
            MeasurementSettings<double> gaps;
            if (!value(v) || !parse_gaps(v, gaps))
                return needs("K:G[,K:G...]: gaps of G >= 1 samples from sample K, at most 16");
            later(Group::Measurement, [gaps](Study<double> &s) {
                s.measurement.gap_count = gaps.gap_count;
                for (int g = 0; g < gaps.gap_count; ++g) {
                    s.measurement.gap_start[g] = gaps.gap_start[g];
                    s.measurement.gap_length[g] = gaps.gap_length[g];
                }
            });
        } else if (flag == "--dropout-handling") {
            if (!value(v) || (v != "bridge" && v != "hold")) return needs("bridge or hold");
            const DropoutHandling d = v == "bridge" ? DropoutHandling::Bridge : DropoutHandling::HoldLast;
            later(Group::Measurement, [d](Study<double> &s) { s.measurement.dropout_handling = d; });
        } else if (flag == "--out") {
            if (!value(v) || v.empty()) return needs("a directory");
            out.out_dir = v;
        } else {
            return "unknown argument '" + flag + "' (see --help)";
        }
    }
    if (out.help || out.list_modes) return "";
    if (out.compare && have_controller) return "--compare runs every controller; drop --controller";
    if (out.out_dir.empty()) return "--out DIR is required (see --help)";
    out.study = LoadedStudy{paper_study<double>(), {}, "", ""};
    if (config) {
        const std::string error = read_study_file(*config, out.study);
        if (!error.empty()) return error;
        if (!out.study.schedule.empty() && (out.compare || have_controller))
            return std::string(out.compare ? "--compare" : "--controller") + " changes the mode, which " + *config +
                   "'s controller.schedule keeps: drop it";
    }
    for (Group g : {Group::ModelAndPlant, Group::PlantOnly, Group::Controller, Group::Measurement})
        for (const Override &o : overrides)
            if (o.group == g) o.apply(out.study.study);
    return "";
}

}  // namespace dpc::sim
