// A scalar signal of a study: a reference angle or rate, or a disturbance channel. It is a
// sum of terms (constant, step, ramp, sinusoid), or a column of a sample table (a CSV file
// read on the host). Plain data, fixed capacity, no heap: the target images evaluate the
// same signals as the host.
//
// Time and samples. A signal is evaluated at a sample k (t = k T) or at a time t (the
// continuous plants' substeps). A sinusoid is given either per second (frequency_Hz:
// argument 2 pi f t + phase) or per sample (cycles_per_sample: argument 2 pi c k + phase,
// with k = t / T between samples), because the paper defines its reference in time and its
// disturbance in samples; each form is evaluated the way it is defined, so that the
// paper's scenario is reproduced bit for bit by its terms.
#pragma once

#include "sim/portable_trig.hpp"
#include "sim/units.hpp"

namespace dpc::sim {

enum class TermKind {
    Constant,  ///< value
    Step,      ///< value from time_s on (0 before)
    Ramp,      ///< value * (t - time_s) from time_s on: value is the slope [unit/s]
    Sine,      ///< value * sin(2 pi frequency t + phase_rad) (or per sample, see per_sample)
};

/// Samples of a table at or after this fraction of a sample before a switch time count as
/// after it: k T rounds below t0 = k T now and then (0.01 * 7 is 0.07000000000000001).
constexpr double kSwitchTimeTolerance = 1e-9;

template <typename Scalar>
struct SignalTerm {
    TermKind kind = TermKind::Constant;
    Scalar value = Scalar(0);      ///< constant, step size, ramp slope [unit/s] or sine amplitude
    Scalar time_s = Scalar(0);     ///< [s] step or ramp start
    Scalar frequency = Scalar(0);  ///< sine: [Hz], or [cycles/sample] when per_sample
    Scalar phase_rad = Scalar(0);  ///< sine phase
    bool per_sample = false;       ///< sine argument in samples (2 pi c k) instead of time
};

/// A column of a sample table: value(k) = data[k * stride], held at the last row after the
/// end (and at the first row before k = 0). Non-owning: the table outlives the signal.
template <typename Scalar>
struct TableColumn {
    const Scalar *data = nullptr;
    long rows = 0;
    int stride = 1;
};

template <typename Scalar>
class Signal {
public:
    static constexpr int kMaxTerms = 16;
    using Term = SignalTerm<Scalar>;

    /// 0 everywhere.
    Signal() = default;

    int term_count() const { return term_count_; }
    const Term &term(int i) const { return terms_[i]; }
    bool is_table() const { return table_.data != nullptr; }
    const TableColumn<Scalar> &table() const { return table_; }

    /// False (and nothing added) when the signal is full or is a table.
    bool add(const Term &t) {
        if (term_count_ >= kMaxTerms || is_table()) return false;
        terms_[term_count_++] = t;
        return true;
    }
    /// Replaces the terms by a table column.
    void set_table(const TableColumn<Scalar> &column) {
        term_count_ = 0;
        table_ = column;
    }
    /// Every term's value (and slope, amplitude) times `factor`; a table cannot be scaled.
    void scale(Scalar factor) {
        for (int i = 0; i < term_count_; ++i) terms_[i].value *= factor;
    }

    /// The value at sample k, t = k T.
    Scalar at_sample(long k, Scalar sample_period_s) const {
        if (is_table()) return table_value(k);
        return sum(sample_period_s * Scalar(k), Scalar(k), sample_period_s, false);
    }
    /// The value at time t (between samples, a table holds the value of sample floor(t / T)).
    Scalar at_time(Scalar t_s, Scalar sample_period_s) const {
        if (is_table()) return table_value(sample_at_or_before(t_s, sample_period_s));
        return sum(t_s, t_s / sample_period_s, sample_period_s, false);
    }
    /// The time derivative at sample k: exact for terms (a step contributes 0), a central
    /// difference for a table (one-sided at its first row).
    Scalar rate_at_sample(long k, Scalar sample_period_s) const {
        if (is_table()) {
            const long lo = k > 0 ? k - 1 : 0;
            return (table_value(k + 1) - table_value(lo)) / (Scalar(k + 1 - lo) * sample_period_s);
        }
        return sum(sample_period_s * Scalar(k), Scalar(k), sample_period_s, true);
    }

private:
    Scalar table_value(long k) const {
        const long last = table_.rows - 1;
        const long row = k < 0 ? 0 : (k > last ? last : k);
        return table_.data[row * table_.stride];
    }

    static long sample_at_or_before(Scalar t_s, Scalar T) {
        const Scalar s = t_s / T + Scalar(kSwitchTimeTolerance);
        long k = static_cast<long>(s);
        if (Scalar(k) > s) --k;  // floor for negative times
        return k;
    }

    /// sum of the terms at time t = sample * T; `derivative` gives d/dt instead.
    Scalar sum(Scalar t, Scalar sample, Scalar T, bool derivative) const {
        const Scalar pi = Scalar(kPi);
        Scalar total = Scalar(0);
        for (int i = 0; i < term_count_; ++i) {
            const Term &u = terms_[i];
            const bool started = t >= u.time_s - Scalar(kSwitchTimeTolerance) * T;
            switch (u.kind) {
                case TermKind::Constant:
                    if (!derivative) total += u.value;
                    break;
                case TermKind::Step:
                    if (!derivative && started) total += u.value;
                    break;
                case TermKind::Ramp:
                    if (started) total += derivative ? u.value : u.value * (t - u.time_s);
                    break;
                case TermKind::Sine: {
                    // omega in rad/s or rad/sample, formed as 2 pi f so that pi f_paper with
                    // f_paper = 2 f rounds to the same bits
                    const Scalar omega = Scalar(2) * pi * u.frequency;
                    const Scalar argument = omega * (u.per_sample ? sample : t) + u.phase_rad;
                    if (!derivative) {
                        total += u.value * scenario_sin(argument);
                    } else {
                        const Scalar omega_rad_s = u.per_sample ? omega / T : omega;
                        total += u.value * omega_rad_s * scenario_cos(argument);
                    }
                    break;
                }
            }
        }
        return total;
    }

    Term terms_[kMaxTerms];
    int term_count_ = 0;
    TableColumn<Scalar> table_;
};

}  // namespace dpc::sim
