// Strict reading of JSON files (nlohmann-json): every key consumed or reported unknown, every
// value checked for type and range, and every error a FileError naming the key path. The
// study files' reader and the design files' reader share it. Host only.
#pragma once

#include <cmath>
#include <set>
#include <string>
#include <vector>

#include <Eigen/Core>
#include <nlohmann/json.hpp>

namespace dpc::sim::strict_json {

using json = nlohmann::json;

/// A reading error: the key path and what was expected there.
struct FileError {
    std::string where;
    std::string what;
};

[[noreturn]] inline void fail(const std::string &where, const std::string &what) { throw FileError{where, what}; }

inline std::string type_name(const json &j) {
    if (j.is_null()) return "null";
    if (j.is_boolean()) return "a boolean";
    if (j.is_number()) return "a number";
    if (j.is_string()) return "a string";
    if (j.is_array()) return "an array";
    return "an object";
}

inline std::string join(const std::vector<std::string> &names) {
    std::string s;
    for (const std::string &n : names) s += (s.empty() ? "" : ", ") + n;
    return s;
}

/// An object being read: every key must be consumed, or it is unknown.
class Object {
public:
    Object(const json &j, std::string path) : j_(j), path_(std::move(path)) {
        if (!j.is_object()) fail(path_, "expected an object, got " + type_name(j));
    }

    std::string key_path(const std::string &key) const { return path_.empty() ? key : path_ + "." + key; }
    bool has(const std::string &key) const { return j_.contains(key); }
    const json *find(const std::string &key) {
        known_.push_back(key);
        const auto it = j_.find(key);
        return it == j_.end() ? nullptr : &*it;
    }
    const json &require(const std::string &key, const std::string &why) {
        const json *v = find(key);
        if (v == nullptr) fail(path_.empty() ? "(top level)" : path_, "missing required key '" + key + "' (" + why + ")");
        return *v;
    }
    /// Call after every find(): a key not asked for is a typo or a field of another version.
    void finish() const {
        for (auto it = j_.begin(); it != j_.end(); ++it) {
            bool known = false;
            for (const std::string &k : known_) known |= k == it.key();
            if (!known) fail(key_path(it.key()), "unknown key (expected one of: " + join(known_) + ")");
        }
    }

private:
    const json &j_;
    std::string path_;
    std::vector<std::string> known_;
};

inline double number(const json &j, const std::string &where) {
    if (!j.is_number()) fail(where, "expected a number, got " + type_name(j));
    const double v = j.get<double>();
    if (!std::isfinite(v)) fail(where, "expected a finite number");
    return v;
}

/// A number in [lo, hi] (open at an end when the flag says so).
inline double number_in(const json &j, const std::string &where, double lo, double hi, bool lo_open, bool hi_open,
                 const std::string &range_text) {
    const double v = number(j, where);
    const bool above = lo_open ? v > lo : v >= lo;
    const bool below = hi_open ? v < hi : v <= hi;
    if (!above || !below) fail(where, "expected " + range_text + ", got " + j.dump());
    return v;
}
inline double positive(const json &j, const std::string &where) {
    return number_in(j, where, 0, HUGE_VAL, true, true, "a number > 0");
}

inline long integer_in(const json &j, const std::string &where, long lo, long hi) {
    const std::string range = "an integer in " + std::to_string(lo) + ".." + std::to_string(hi);
    if (!j.is_number()) fail(where, "expected " + range + ", got " + type_name(j));
    const double v = j.get<double>();
    if (!(v == std::floor(v)) || v < static_cast<double>(lo) || v > static_cast<double>(hi))
        fail(where, "expected " + range + ", got " + j.dump());
    return static_cast<long>(v);
}

inline bool boolean(const json &j, const std::string &where) {
    if (!j.is_boolean()) fail(where, "expected true or false, got " + type_name(j));
    return j.get<bool>();
}

inline std::string one_of(const json &j, const std::string &where, const std::vector<std::string> &names) {
    if (j.is_string())
        for (const std::string &n : names)
            if (j.get<std::string>() == n) return n;
    fail(where, "expected one of " + join(names) + ", got " + j.dump());
}

template <int R, int C>
Eigen::Matrix<double, R, C> matrix(const json &j, const std::string &where) {
    const std::string shape = "a " + std::to_string(R) + "x" + std::to_string(C) + " matrix (" + std::to_string(R) +
                              " rows of " + std::to_string(C) + " numbers)";
    if (!j.is_array() || j.size() != R)
        fail(where, "expected " + shape + ", got " + (j.is_array() ? std::to_string(j.size()) + " rows" : type_name(j)));
    Eigen::Matrix<double, R, C> m;
    for (int r = 0; r < R; ++r) {
        const json &row = j[static_cast<size_t>(r)];
        const std::string row_where = where + "[" + std::to_string(r) + "]";
        if (!row.is_array() || row.size() != C)
            fail(row_where, "expected " + shape + ", got a row of " +
                                (row.is_array() ? std::to_string(row.size()) + " entries" : type_name(row)));
        for (int c = 0; c < C; ++c) m(r, c) = number(row[static_cast<size_t>(c)], row_where + "[" + std::to_string(c) + "]");
    }
    return m;
}

/// Duplicate keys are an error (nlohmann keeps the last one silently).
inline json parse_strict(const std::string &text) {
    std::vector<std::set<std::string>> open_objects;
    std::string duplicate;
    const json::parser_callback_t check = [&](int, json::parse_event_t event, json &parsed) {
        if (event == json::parse_event_t::object_start) open_objects.emplace_back();
        if (event == json::parse_event_t::object_end && !open_objects.empty()) open_objects.pop_back();
        if (event == json::parse_event_t::key && !open_objects.empty() &&
            !open_objects.back().insert(parsed.get<std::string>()).second && duplicate.empty())
            duplicate = parsed.get<std::string>();
        return true;
    };
    json j = json::parse(text, check, /*allow_exceptions=*/true, /*ignore_comments=*/true);
    if (!duplicate.empty()) fail(duplicate, "duplicate key");
    return j;
}

}  // namespace dpc::sim::strict_json
