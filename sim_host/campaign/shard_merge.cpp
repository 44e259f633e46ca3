#include "shard_merge.hpp"

#include <algorithm>
#include <cctype>
#include <cerrno>
#include <climits>
#include <cmath>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <map>

#include "sim/mode_names.hpp"
#include "sim/paper_study.hpp"
#include "whole_number.hpp"

namespace dpc::sim {

namespace {

constexpr long kFirstRowLine = 3;  ///< line 1 is the campaign line, line 2 the columns
constexpr const char *kHeaderPrefix = "# dpc_campaign ";

/// The pieces of `text` between the separators (an empty piece where two meet or at an end).
std::vector<std::string> split(const std::string &text, char separator) {
    std::vector<std::string> pieces;
    size_t start = 0;
    for (;;) {
        const size_t at = text.find(separator, start);
        pieces.push_back(text.substr(start, at == std::string::npos ? std::string::npos : at - start));
        if (at == std::string::npos) return pieces;
        start = at + 1;
    }
}

/// Where two campaign lines first differ, word by word: "'seed=2', not 'seed=1'".
std::string first_difference(const std::string &line, const std::string &reference) {
    const std::vector<std::string> a = split(line, ' '), b = split(reference, ' ');
    for (size_t i = 0; i < std::max(a.size(), b.size()); ++i) {
        const std::string mine = i < a.size() ? "'" + a[i] + "'" : "nothing";
        const std::string theirs = i < b.size() ? "'" + b[i] + "'" : "nothing";
        if (mine != theirs) return mine + ", not " + theirs;
    }
    return "";
}

/// A line quoted in a message, cut where it would drown the message.
std::string quoted(const std::string &line) {
    constexpr size_t kShown = 80;
    return "'" + (line.size() > kShown ? line.substr(0, kShown) + "..." : line) + "'";
}

bool parse_unsigned(const std::string &s, unsigned long long &v) {
    if (s.empty() || !std::isdigit(static_cast<unsigned char>(s[0]))) return false;
    char *end = nullptr;
    errno = 0;
    v = std::strtoull(s.c_str(), &end, 10);
    return errno == 0 && end == s.c_str() + s.size();
}

/// A number as the writer prints it (%.17g, or inf), nothing around it.
bool parse_real(const std::string &s, double &v) {
    if (s.empty() || std::isspace(static_cast<unsigned char>(s[0]))) return false;
    char *end = nullptr;
    errno = 0;
    v = std::strtod(s.c_str(), &end);
    return errno == 0 && end == s.c_str() + s.size() && !std::isnan(v);
}

std::string mode_list(const std::vector<Mode> &modes, size_t from = 0) {
    std::string list;
    for (size_t i = from; i < modes.size(); ++i) list += (list.empty() ? "" : ",") + std::string(mode_name(modes[i]));
    return list;
}

// Where each field stands in a row: the positions in kRunsCsvColumns, which line 2 of every
// shard must equal (checked before any row is read).
constexpr size_t kRunColumn = 0, kModeColumn = 1, kFirstDrawColumn = 2, kDelayErrorColumn = 9,
                 kNoiseSeedColumn = 10, kBoundedColumn = 11, kFirstRmsColumn = 12;

/// Checks one data row against the run it must be (`expected_run`, `expected_mode`, whose
/// draws are `draw`) and reads its outcome into `r`: "" or what is wrong.
std::string read_row(const std::vector<std::string> &f, const std::vector<std::string> &columns,
                     const CampaignSpec &spec, long expected_run, Mode expected_mode, const RunDraw &draw,
                     RunRecord &r) {
    if (f.size() != columns.size())
        return "expected " + std::to_string(columns.size()) + " fields, got " + std::to_string(f.size());
    long long run = 0;
    if (!parse_whole_number(f[kRunColumn], 0, spec.runs - 1, run))
        return "run: expected a run index in 0.." + std::to_string(spec.runs - 1) + " (runs=" +
               std::to_string(spec.runs) + " on line 1), got '" + f[kRunColumn] + "'";
    Mode mode = Mode::Proposed;
    if (!mode_from_name(f[kModeColumn], mode)) return "mode: unknown controller '" + f[kModeColumn] + "'";
    if (run != expected_run || mode != expected_mode)
        return "run " + std::to_string(run) + " " + mode_name(mode) + " where run " + std::to_string(expected_run) +
               " " + mode_name(expected_mode) + " belongs (the rows go by run, each run once, its controllers in "
               "the order of line 1: " + mode_list(spec.modes) + ")";
    const std::string not_drawn = " is not run " + std::to_string(run) + "'s draw of seed " + std::to_string(spec.seed);
    const double drawn[] = {draw.Ixx_factor, draw.Iyy_factor, draw.Izz_factor, draw.Ixz_factor,
                            draw.S_factor,   draw.gamma_factor, draw.mass_kg};
    for (size_t c = kFirstDrawColumn; c < kFirstDrawColumn + std::size(drawn); ++c) {
        double v = 0;
        if (!parse_real(f[c], v)) return columns[c] + ": expected a number, got '" + f[c] + "'";
        if (v != drawn[c - kFirstDrawColumn]) return columns[c] + " = " + f[c] + not_drawn;
    }
    long long delay_error = 0;
    if (!parse_whole_number(f[kDelayErrorColumn], -spec.delay_error_max, spec.delay_error_max, delay_error) ||
        delay_error != draw.delay_error)
        return columns[kDelayErrorColumn] + " = " + f[kDelayErrorColumn] + not_drawn;
    unsigned long long noise_seed = 0;
    if (!parse_unsigned(f[kNoiseSeedColumn], noise_seed) || noise_seed != draw.noise_seed)
        return columns[kNoiseSeedColumn] + " = " + f[kNoiseSeedColumn] + not_drawn;
    long long bounded = 0;
    if (!parse_whole_number(f[kBoundedColumn], 0, 1, bounded))
        return columns[kBoundedColumn] + ": expected 0 or 1, got '" + f[kBoundedColumn] + "'";
    r.draw = draw;
    r.mode = mode;
    r.bounded = bounded == 1;
    for (size_t a = 0; a < 3; ++a) {
        const size_t c = kFirstRmsColumn + a;
        double v = 0;
        // an unbounded run's RMS is infinite by definition (campaign.hpp), a bounded one's finite
        if (!parse_real(f[c], v) || (r.bounded ? !(std::isfinite(v) && v >= 0) : v != HUGE_VAL))
            return columns[c] + ": expected " + (r.bounded ? "a finite RMS >= 0 (bounded = 1)" : "inf (bounded = 0)") +
                   ", got '" + f[c] + "'";
        r.last60_rms_deg[a] = v;
    }
    return "";
}

}  // namespace

long runs_csv_line(size_t row) { return kFirstRowLine + static_cast<long>(row); }

std::string campaign_from_runs_csv_header(const std::string &header, CampaignSpec &spec) {
    const std::string prefix = kHeaderPrefix;
    if (header.rfind(prefix, 0) != 0)
        return "not a dpc_campaign runs.csv: expected '" + prefix + "runs=...', got " + quoted(header);
    std::map<std::string, std::string> value;
    for (const std::string &word : split(header.substr(prefix.size()), ' ')) {
        const size_t eq = word.find('=');
        if (eq == std::string::npos) return "the campaign line's word '" + word + "' is not key=value";
        value[word.substr(0, eq)] = word.substr(eq + 1);
    }
    CampaignSpec c;
    c.base = LoadedStudy{paper_study<double>(), {}, "", ""};
    long long runs = 0, steps = 0;
    unsigned long long seed = 0;
    if (!parse_whole_number(value["runs"], 1, LONG_MAX, runs)) return "runs=" + value["runs"] + ": expected a count >= 1";
    if (!parse_unsigned(value["seed"], seed)) return "seed=" + value["seed"] + ": expected an integer >= 0";
    if (!parse_whole_number(value["steps"], 1, LONG_MAX, steps)) return "steps=" + value["steps"] + ": expected a count >= 1";
    const std::string &precision = value["precision"];
    if (precision != precision_name(Precision::Float) && precision != precision_name(Precision::Double))
        return "precision=" + precision + ": expected float or double";
    c.modes.clear();
    for (const std::string &name : split(value["modes"], ',')) {
        Mode m = Mode::Proposed;
        if (!mode_from_name(name, m)) return "modes=" + value["modes"] + ": unknown controller '" + name + "'";
        c.modes.push_back(m);
    }
    c.runs = static_cast<long>(runs);
    c.seed = seed;
    c.base.study.steps = static_cast<long>(steps);
    c.precision = precision == precision_name(Precision::Double) ? Precision::Double : Precision::Float;
    c.study_id = value["study"];
    // The draws' settings that are not read above must be this dpc_campaign's own.
    const std::string own = runs_csv_header(c);
    if (own != header) return "a campaign this dpc_campaign does not draw: " + first_difference(header, own);
    spec = c;
    return "";
}

std::string read_runs_csv(const std::string &path, RunsShard &shard) {
    std::ifstream in(path);
    if (!in) return "cannot read '" + path + "' (" + std::strerror(errno) + ")";
    std::string line;
    long line_no = 0;
    bool unended = false;  // the line read last has no newline: the writer ends every line
    auto next = [&] {
        ++line_no;
        if (!std::getline(in, line)) return false;
        unended = in.eof();
        return true;
    };
    auto at = [&](const std::string &what) { return path + ":" + std::to_string(line_no) + ": " + what; };
    const std::string truncated = "the line has no end: the file is truncated";

    RunsShard s;
    s.path = path;
    if (!next()) return at("the file is empty, not a dpc_campaign runs.csv");
    if (unended) return at(truncated);
    const std::string why = campaign_from_runs_csv_header(line, s.spec);
    if (!why.empty()) return at(why);
    s.header = line;
    if (!next()) return at("expected the columns '" + std::string(kRunsCsvColumns) + "', the file ends");
    if (unended) return at(truncated);
    if (line != kRunsCsvColumns)
        return at("expected the columns '" + std::string(kRunsCsvColumns) + "', got " + quoted(line));
    const std::vector<std::string> columns = split(kRunsCsvColumns, ',');
    const std::vector<Mode> &modes = s.spec.modes;
    RunDraw draw;
    while (next()) {
        if (unended) return at(truncated);
        const size_t row = s.records.size(), slot = row % modes.size();
        const std::vector<std::string> fields = split(line, ',');
        long run = 0;
        if (row == 0) {  // the shard's first run is its own; it must start with the first mode
            long long first = 0;
            if (!fields.empty() && parse_whole_number(fields[0], 0, s.spec.runs - 1, first)) run = static_cast<long>(first);
        } else {
            run = s.records.front().draw.index + static_cast<long>(row / modes.size());
        }
        if (slot == 0) draw = draw_run(s.spec, run);
        RunRecord r;
        const std::string bad = read_row(fields, columns, s.spec, run, modes[slot], draw, r);
        if (!bad.empty()) return at(bad);
        s.records.push_back(r);
    }
    if (in.bad()) return "cannot read '" + path + "' (read error)";
    --line_no;  // the last line read
    const size_t done = s.records.size() % modes.size();
    if (done != 0)
        return at("the file is truncated: run " + std::to_string(s.records.back().draw.index) + " ends after " +
                  mode_name(modes[done - 1]) + ", without " + mode_list(modes, done));
    shard = std::move(s);
    return "";
}

std::string merge_shards(const std::vector<RunsShard> &shards, CampaignSpec &spec, std::vector<RunRecord> &records) {
    if (shards.empty()) return "no shard to merge";
    const RunsShard &reference = shards.front();
    for (const RunsShard &s : shards)
        if (s.header != reference.header)
            return s.path + ":1: a shard of another campaign than " + reference.path + "'s: " +
                   first_difference(s.header, reference.header);
    const long runs = reference.spec.runs;
    const size_t per_run = reference.spec.modes.size();
    std::vector<const RunsShard *> by_first_run;
    for (const RunsShard &s : shards)
        if (!s.records.empty()) by_first_run.push_back(&s);
    std::stable_sort(by_first_run.begin(), by_first_run.end(), [](const RunsShard *a, const RunsShard *b) {
        return a->records.front().draw.index < b->records.front().draw.index;
    });
    auto first_run = [](const RunsShard &s) { return s.records.front().draw.index; };
    auto last_run = [](const RunsShard &s) { return s.records.back().draw.index; };
    auto line_of = [&](const RunsShard &s, long run) {
        return std::to_string(runs_csv_line(static_cast<size_t>(run - first_run(s)) * per_run));
    };
    auto missing = [&](long from, long to, const RunsShard *before, const RunsShard *after) {
        std::string m = (from == to ? "run " + std::to_string(from) + " is"
                                    : "runs " + std::to_string(from) + ".." + std::to_string(to) + " are") +
                        " in no shard (";
        if (before != nullptr)
            m += before->path + ":" + std::to_string(runs_csv_line(before->records.size() - 1)) + " ends with run " +
                 std::to_string(last_run(*before));
        if (before != nullptr && after != nullptr) m += ", ";
        if (after != nullptr) m += after->path + ":" + line_of(*after, first_run(*after)) + " starts with run " +
                                   std::to_string(first_run(*after));
        if (before == nullptr && after == nullptr) m += "every shard is empty";
        return m + ")";
    };
    std::vector<RunRecord> all;
    const RunsShard *previous = nullptr;
    long next = 0;
    for (const RunsShard *s : by_first_run) {
        if (first_run(*s) > next) return missing(next, first_run(*s) - 1, previous, s);
        if (first_run(*s) < next)
            return s->path + ":" + line_of(*s, first_run(*s)) + ": run " + std::to_string(first_run(*s)) +
                   " is also in " + previous->path + ":" + line_of(*previous, first_run(*s)) +
                   (s->path == previous->path ? " (the same shard given twice)" : "");
        all.insert(all.end(), s->records.begin(), s->records.end());
        next = last_run(*s) + 1;
        previous = s;
    }
    if (next < runs) return missing(next, runs - 1, previous, nullptr);
    spec = reference.spec;
    records = std::move(all);
    return "";
}

}  // namespace dpc::sim
