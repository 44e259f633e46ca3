// A campaign's runs.csv read back and its shards merged: what dpc_campaign writes reads back
// to the same records and shards in any order merge to the whole campaign; a shard cut short,
// reordered, duplicated, of another campaign or not a runs.csv at all is refused with one
// message naming the file and the line.
#include <doctest/doctest.h>

#include <filesystem>
#include <sstream>
#include <string>
#include <vector>

#include "campaign.hpp"
#include "shard_merge.hpp"
#include "sim/paper_study.hpp"
#include "support/temp_files.hpp"

using namespace dpc;
using namespace dpc::sim;
using dpc::test::fresh_temp_dir;
using dpc::test::read_text;
using dpc::test::write_text;
namespace fs = std::filesystem;

namespace {

constexpr long kRuns = 6;  ///< of five controllers each: lines 3..32

CampaignSpec small_campaign(std::uint64_t seed) {
    CampaignSpec spec;
    spec.base = LoadedStudy{paper_study<double>(), {}, "", ""};
    spec.base.study.steps = 40;
    spec.runs = kRuns;
    spec.seed = seed;
    spec.study_id = study_fingerprint(spec.base);
    return spec;
}

/// The runs.csv of runs [first, last) of `spec`, as text.
std::string runs_csv_text(const CampaignSpec &spec, long first, long last, const fs::path &dir) {
    const fs::path file = dir / "scratch.csv";
    REQUIRE(write_runs_csv(spec, run_campaign(spec, first, last, 2), file.string()));
    return read_text(file);
}

std::vector<std::string> lines_of(const std::string &text) {
    std::vector<std::string> lines;
    std::istringstream in(text);
    for (std::string line; std::getline(in, line);) lines.push_back(line);
    return lines;
}

std::string text_of(const std::vector<std::string> &lines) {
    std::string text;
    for (const std::string &l : lines) text += l + "\n";
    return text;
}

std::vector<std::string> fields_of(const std::string &line) {
    std::vector<std::string> f;
    std::istringstream in(line);
    for (std::string cell; std::getline(in, cell, ',');) f.push_back(cell);
    return f;
}

std::string join_fields(const std::vector<std::string> &f) {
    std::string line;
    for (size_t i = 0; i < f.size(); ++i) line += (i ? "," : "") + f[i];
    return line;
}

/// `text` with field `column` (0-based) of line `line` (1-based) set to `value`.
std::string with_field(const std::string &text, size_t line, size_t column, const std::string &value) {
    std::vector<std::string> lines = lines_of(text);
    std::vector<std::string> f = fields_of(lines[line - 1]);
    f[column] = value;
    lines[line - 1] = join_fields(f);
    return text_of(lines);
}

std::string field(const std::string &text, size_t line, size_t column) {
    return fields_of(lines_of(text)[line - 1])[column];
}

bool same(const RunRecord &a, const RunRecord &b) {
    const RunDraw &x = a.draw, &y = b.draw;
    return x.index == y.index && a.mode == b.mode && x.Ixx_factor == y.Ixx_factor && x.Iyy_factor == y.Iyy_factor &&
           x.Izz_factor == y.Izz_factor && x.Ixz_factor == y.Ixz_factor && x.S_factor == y.S_factor &&
           x.gamma_factor == y.gamma_factor && x.mass_kg == y.mass_kg && x.delay_error == y.delay_error &&
           x.noise_seed == y.noise_seed && a.bounded == b.bounded && a.last60_rms_deg == b.last60_rms_deg;
}

/// Writes `text` as `dir`/`name`/runs.csv and reads it: the reader's message, "" if accepted.
std::string read_as(const fs::path &dir, const std::string &name, const std::string &text, RunsShard &shard) {
    fs::create_directories(dir / name);
    const fs::path file = dir / name / "runs.csv";
    write_text(file, text);
    return read_runs_csv(file.string(), shard);
}

std::string path_of(const fs::path &dir, const std::string &name) { return (dir / name / "runs.csv").string(); }

}  // namespace

TEST_CASE("a runs.csv reads back to its records, and shards in any order merge to the whole campaign") {
    const fs::path dir = fresh_temp_dir("campaign_merge_good");
    const CampaignSpec spec = small_campaign(42);
    const std::vector<RunRecord> whole = run_campaign(spec, 0, kRuns, 2);
    REQUIRE(write_runs_csv(spec, whole, (dir / "whole.csv").string()));
    RunsShard back;
    REQUIRE(read_runs_csv((dir / "whole.csv").string(), back) == "");
    CHECK(back.header == runs_csv_header(spec));
    CHECK(runs_csv_header(back.spec) == runs_csv_header(spec));
    REQUIRE(back.records.size() == whole.size());
    for (size_t i = 0; i < whole.size(); ++i) CHECK(same(back.records[i], whole[i]));

    RunsShard head, tail, empty;
    REQUIRE(read_as(dir, "head", runs_csv_text(spec, 0, 2, dir), head) == "");
    REQUIRE(read_as(dir, "tail", runs_csv_text(spec, 2, kRuns, dir), tail) == "");
    REQUIRE(read_as(dir, "empty", runs_csv_text(spec, 4, 4, dir), empty) == "");  // a shard may hold no run
    CampaignSpec merged_spec;
    std::vector<RunRecord> merged;
    REQUIRE(merge_shards({tail, empty, head}, merged_spec, merged) == "");
    CHECK(runs_csv_header(merged_spec) == runs_csv_header(spec));
    REQUIRE(merged.size() == whole.size());
    for (size_t i = 0; i < whole.size(); ++i) CHECK(same(merged[i], whole[i]));
}

TEST_CASE("a runs.csv cut short, reordered, duplicated, edited or not a runs.csv is refused at its line") {
    const fs::path dir = fresh_temp_dir("campaign_merge_bad");
    const CampaignSpec spec = small_campaign(42);
    const std::string good = runs_csv_text(spec, 0, kRuns, dir);
    const std::vector<std::string> lines = lines_of(good);
    REQUIRE(lines.size() == 2 + kRuns * 5);
    auto without_lines_after = [&](size_t n) { return text_of({lines.begin(), lines.begin() + static_cast<long>(n)}); };
    auto swapped = [&](size_t a, size_t b) {  // lines a and b (1-based) exchanged
        std::vector<std::string> l = lines;
        std::swap(l[a - 1], l[b - 1]);
        return text_of(l);
    };
    auto inserted = [&](size_t after, std::vector<std::string> extra) {
        std::vector<std::string> l = lines;
        l.insert(l.begin() + static_cast<long>(after), extra.begin(), extra.end());
        return text_of(l);
    };
    const std::string foreign = runs_csv_text(small_campaign(43), 0, kRuns, dir);
    const std::string columns = kRunsCsvColumns;
    std::string reordered_columns = columns;
    reordered_columns.replace(reordered_columns.find("mass_kg,delay_error"), 19, "delay_error,mass_kg");
    std::string other_spread = lines[0];
    const size_t spread_at = other_spread.find("inertia_spread=");
    other_spread.replace(spread_at, other_spread.find(' ', spread_at) - spread_at, "inertia_spread=0.3");
    auto replaced = [&](size_t n, const std::string &line) {  // line n (1-based) replaced
        std::vector<std::string> l = lines;
        l[n - 1] = line;
        return text_of(l);
    };
    struct Bad {
        const char *name;
        std::string text;
        std::string message;  ///< after "<path>:"
    };
    const std::string seed_draw = "'s draw of seed 42";
    const Bad bad[] = {
        {"empty", "", "1: the file is empty, not a dpc_campaign runs.csv"},
        {"trajectory", "k,t_s,phi\n0,0,0\n",
         "1: not a dpc_campaign runs.csv: expected '# dpc_campaign runs=...', got 'k,t_s,phi'"},
        {"cut_in_line_1", lines[0].substr(0, 30), "1: the line has no end: the file is truncated"},
        {"other_spread", text_of({other_spread, columns}),
         "1: a campaign this dpc_campaign does not draw: 'inertia_spread=0.3', not 'inertia_spread=0.20000000000000001'"},
        {"no_columns", without_lines_after(1), "2: expected the columns '" + columns + "', the file ends"},
        {"reordered_columns", text_of({lines[0], reordered_columns}),
         "2: expected the columns '" + columns + "', got '" + reordered_columns.substr(0, 80) + "...'"},
        {"cut_in_a_row", good.substr(0, good.find(lines[6]) + lines[6].size() / 2),
         "7: the line has no end: the file is truncated"},
        {"cut_without_its_last_newline", good.substr(0, good.size() - 1), "32: the line has no end: the file is truncated"},
        {"cut_inside_a_run", without_lines_after(9),
         "9: the file is truncated: run 1 ends after dob-hold, without corrected,classic,none"},
        {"modes_swapped", swapped(3, 4),
         "3: run 0 dob-hold where run 0 proposed belongs (the rows go by run, each run once, its controllers in the "
         "order of line 1: proposed,dob-hold,corrected,classic,none)"},
        {"runs_swapped", swapped(8, 13), "8: run 2 proposed where run 1 proposed belongs"},
        {"row_twice", inserted(5, {lines[4]}), "6: run 0 corrected where run 0 classic belongs"},
        {"run_twice", inserted(7, {lines[2], lines[3], lines[4], lines[5], lines[6]}),
         "8: run 0 proposed where run 1 proposed belongs"},
        {"rows_of_another_seed", text_of({lines[0], lines[1], lines_of(foreign)[2]}),
         "3: Ixx_factor = " + field(foreign, 3, 2) + " is not run 0" + seed_draw},
        {"mass_edited", with_field(good, 14, 8, "9.5"), "14: mass_kg = 9.5 is not run 2" + seed_draw},
        {"delay_error_edited", with_field(good, 3, 9, "7"), "3: delay_error = 7 is not run 0" + seed_draw},
        {"noise_seed_edited", with_field(good, 3, 10, "12"), "3: noise_seed = 12 is not run 0" + seed_draw},
        {"short_row", replaced(4, lines[3].substr(0, lines[3].rfind(','))), "4: expected 15 fields, got 14"},
        {"run_beyond_the_campaign", with_field(good, 3, 0, "6"),
         "3: run: expected a run index in 0..5 (runs=6 on line 1), got '6'"},
        {"unknown_controller", with_field(good, 5, 1, "pid"), "5: mode: unknown controller 'pid'"},
        {"bounded_not_0_or_1", with_field(good, 3, 11, "2"), "3: bounded: expected 0 or 1, got '2'"},
        {"unbounded_with_a_finite_rms", with_field(good, 3, 11, "0"),
         "3: rms_phi_deg: expected inf (bounded = 0), got '" + field(good, 3, 12) + "'"},
        {"bounded_with_an_infinite_rms", with_field(with_field(good, 3, 11, "1"), 3, 13, "inf"),
         "3: rms_theta_deg: expected a finite RMS >= 0 (bounded = 1), got 'inf'"},
    };
    REQUIRE(field(good, 3, 11) == "1");  // the fixture's first row is bounded
    for (const Bad &b : bad) {
        CAPTURE(b.name);
        RunsShard shard;
        shard.path = "untouched";
        const std::string message = read_as(dir, b.name, b.text, shard);
        CAPTURE(message);
        CHECK(message.rfind(path_of(dir, b.name) + ":" + b.message, 0) == 0);
        CHECK(message.find('\n') == std::string::npos);
        CHECK(shard.path == "untouched");
    }
    RunsShard none;
    const std::string missing = read_runs_csv((dir / "absent" / "runs.csv").string(), none);
    CHECK(missing.rfind("cannot read '" + (dir / "absent" / "runs.csv").string() + "' (", 0) == 0);
}

TEST_CASE("shards of another campaign, with a gap, or overlapping are refused, naming the file and line") {
    const fs::path dir = fresh_temp_dir("campaign_merge");
    const CampaignSpec spec = small_campaign(42);
    CampaignSpec other_study = small_campaign(42);
    other_study.base.study.model.mass = 9;
    other_study.study_id = study_fingerprint(other_study.base);
    REQUIRE(other_study.study_id != spec.study_id);
    RunsShard head, tail, cut_head, overlapping, empty, seed43, study2;
    REQUIRE(read_as(dir, "head", runs_csv_text(spec, 0, 3, dir), head) == "");
    REQUIRE(read_as(dir, "tail", runs_csv_text(spec, 3, kRuns, dir), tail) == "");
    REQUIRE(read_as(dir, "cut_head", runs_csv_text(spec, 0, 2, dir), cut_head) == "");  // cut at a run's end
    REQUIRE(read_as(dir, "overlapping", runs_csv_text(spec, 2, kRuns, dir), overlapping) == "");
    REQUIRE(read_as(dir, "empty", runs_csv_text(spec, 0, 0, dir), empty) == "");
    REQUIRE(read_as(dir, "seed43", runs_csv_text(small_campaign(43), 3, kRuns, dir), seed43) == "");
    REQUIRE(read_as(dir, "study2", runs_csv_text(other_study, 3, kRuns, dir), study2) == "");
    auto merge_message = [](const std::vector<RunsShard> &shards) {
        CampaignSpec s;
        s.runs = -1;
        std::vector<RunRecord> r;
        const std::string message = merge_shards(shards, s, r);
        CHECK(s.runs == -1);  // nothing written on a refusal
        CHECK(r.empty());
        return message;
    };
    const std::string h = path_of(dir, "head"), t = path_of(dir, "tail");
    CHECK(merge_message({head, seed43}) == path_of(dir, "seed43") + ":1: a shard of another campaign than " + h +
                                               "'s: 'seed=43', not 'seed=42'");
    CHECK(merge_message({head, study2}) == path_of(dir, "study2") + ":1: a shard of another campaign than " + h +
                                               "'s: 'study=" + other_study.study_id + "', not 'study=" +
                                               spec.study_id + "'");
    CHECK(merge_message({tail, cut_head}) == "run 2 is in no shard (" + path_of(dir, "cut_head") +
                                                 ":12 ends with run 1, " + t + ":3 starts with run 3)");
    CHECK(merge_message({head}) == "runs 3..5 are in no shard (" + h + ":17 ends with run 2)");
    CHECK(merge_message({tail}) == "runs 0..2 are in no shard (" + t + ":3 starts with run 3)");
    CHECK(merge_message({empty}) == "runs 0..5 are in no shard (every shard is empty)");
    CHECK(merge_message({overlapping, head}) ==
          path_of(dir, "overlapping") + ":3: run 2 is also in " + h + ":13");
    CHECK(merge_message({head, tail, head}) == h + ":3: run 0 is also in " + h + ":3 (the same shard given twice)");
    CHECK(merge_message({}) == "no shard to merge");
}
