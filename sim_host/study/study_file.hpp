// Study files: a Study as JSON (nlohmann-json), with the reference and the disturbance as
// sums of terms or as CSV tables. Reading is strict and complete before anything runs: an
// unknown key, a wrong type, an out-of-range value, a missing required key, a matrix of the
// wrong shape or a bad CSV line is a one-line message naming the key (or the CSV file and
// line). The schema is documented in docs/studies.md ("Scenario files"). Host only.
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "design_schedule.hpp"
#include "sim/study.hpp"

namespace dpc::sim {

/// A study with the storage its table signals point into. Copies share the storage, so a
/// copy's study stays valid as long as any copy lives.
struct LoadedStudy {
    Study<double> study;
    std::vector<std::shared_ptr<const std::vector<double>>> tables;
    std::string reference_csv;    ///< path the reference table came from ("" for terms)
    std::string disturbance_csv;  ///< path the disturbance table came from ("" for terms)
    DesignSchedule schedule{};    ///< controller.schedule: the designs switched to during the run
};

/// Reads `path` over the paper study's defaults (fields a file leaves out keep them; the
/// plant's fields default to the model's). Returns "" on success, else the message:
/// "<path>: <key>: <what was expected>" or "<csv path>:<line>: <what was expected>".
/// On error `out` is not changed.
std::string read_study_file(const std::string &path, LoadedStudy &out);

/// The same from JSON text; CSV paths are relative to `base_dir`; `source` names the
/// text in messages.
std::string read_study_json(const std::string &text, const std::string &source, const std::string &base_dir,
                            LoadedStudy &out);

/// A study file that carries one more top-level section for another tool (a design file's
/// "design"): the study is read exactly as by read_study_json, and the section, left out of
/// it, is handed back as JSON text in `section_json` ("" when the file has none). The
/// section's own keys are the caller's to check.
std::string read_study_json_with_section(const std::string &text, const std::string &source,
                                        const std::string &base_dir, const std::string &section, LoadedStudy &out,
                                        std::string &section_json);

/// The same from a file (CSV paths relative to its folder).
std::string read_study_file_with_section(const std::string &path, const std::string &section, LoadedStudy &out,
                                         std::string &section_json);

/// The study as a complete study file (every key written), which read_study_json reads
/// back to the same bits. Table signals are written as their CSV paths.
std::string study_to_json(const LoadedStudy &s);

}  // namespace dpc::sim
