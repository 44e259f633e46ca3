// The Monte Carlo campaign (host side), as dpc_campaign flies it: every run's draws and, per
// mode, whether it stayed bounded and its last-60 % RMS; the columns of dpc_campaign's
// runs.csv, as numpy arrays.
#include <pybind11/numpy.h>

#include <algorithm>
#include <thread>

#include "bindings.hpp"
#include "campaign.hpp"

namespace dpc::python {

namespace {

using sim::RunRecord;

template <typename T, typename Field>
py::array_t<T> record_column(const std::vector<RunRecord> &records, Field field) {
    py::array_t<T> a(static_cast<py::ssize_t>(records.size()));
    T *out = a.mutable_data();
    for (const RunRecord &r : records) *out++ = static_cast<T>(field(r));
    return a;
}

py::dict campaign(const sim::LoadedStudy &study, long runs, std::uint64_t seed, unsigned threads,
                  const std::string &precision, long shard, long shards) {
    if (runs < 1 || runs > 10000000L)
        throw py::value_error("runs: expected 1 <= runs <= 10000000, got " + std::to_string(runs));
    if (shards < 1 || shards > 1000000L || shard < 0 || shard >= shards)
        throw py::value_error("shard: expected (I, N) with 0 <= I < N <= 1000000, got (" + std::to_string(shard) + ", " +
                              std::to_string(shards) + ")");
    if (precision != "float" && precision != "double")
        throw py::value_error("precision: expected float or double, got '" + precision + "'");
    sim::CampaignSpec spec;
    spec.base = study;
    spec.runs = runs;
    spec.seed = seed;
    spec.precision = precision == "float" ? sim::Precision::Float : sim::Precision::Double;
    spec.study_id = sim::study_fingerprint(spec.base);
    const unsigned workers = threads > 0 ? threads : std::max(1u, std::thread::hardware_concurrency());
    std::vector<RunRecord> records;
    {
        py::gil_scoped_release unlocked;
        const sim::ShardRuns slice = sim::shard_runs(runs, shard, shards);
        records = sim::run_campaign(spec, slice.first, slice.last, workers);
    }
    py::dict d;
    d["run"] = record_column<std::int64_t>(records, [](const RunRecord &r) { return r.draw.index; });
    py::list modes;
    for (const RunRecord &r : records) modes.append(mode_name(r.mode));
    d["mode"] = py::module_::import("numpy").attr("array")(modes);
    d["Ixx_factor"] = record_column<double>(records, [](const RunRecord &r) { return r.draw.Ixx_factor; });
    d["Iyy_factor"] = record_column<double>(records, [](const RunRecord &r) { return r.draw.Iyy_factor; });
    d["Izz_factor"] = record_column<double>(records, [](const RunRecord &r) { return r.draw.Izz_factor; });
    d["Ixz_factor"] = record_column<double>(records, [](const RunRecord &r) { return r.draw.Ixz_factor; });
    d["S_factor"] = record_column<double>(records, [](const RunRecord &r) { return r.draw.S_factor; });
    d["gamma_factor"] = record_column<double>(records, [](const RunRecord &r) { return r.draw.gamma_factor; });
    d["mass_kg"] = record_column<double>(records, [](const RunRecord &r) { return r.draw.mass_kg; });
    d["delay_error"] = record_column<std::int64_t>(records, [](const RunRecord &r) { return r.draw.delay_error; });
    d["noise_seed"] = record_column<std::uint64_t>(records, [](const RunRecord &r) { return r.draw.noise_seed; });
    d["bounded"] = record_column<bool>(records, [](const RunRecord &r) { return r.bounded; });
    py::array_t<double> rms({static_cast<py::ssize_t>(records.size()), py::ssize_t{3}});
    double *out = rms.mutable_data();
    for (const RunRecord &r : records)
        for (double v : r.last60_rms_deg) *out++ = v;
    d["rms_deg"] = rms;
    d["header"] = sim::runs_csv_header(spec);
    return d;
}

}  // namespace

void bind_campaign(py::module_ &m) {
    m.def("campaign", &campaign, py::arg("study"), py::arg("runs") = 1000, py::arg("seed") = 1,
          py::arg("threads") = 0, py::arg("precision") = "float", py::arg("shard") = 0, py::arg("shards") = 1);
}

}  // namespace dpc::python
