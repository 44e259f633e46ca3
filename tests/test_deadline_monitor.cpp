// The deadline monitor of the timer-driven loop (firmware/loop/fc_deadline.h), fed
// synthetic times: what counts as an overrun, a late start and a missed tick, and the
// 32-to-64-bit time base across the counter's wrap.
#include <doctest/doctest.h>

#include <cstdint>

#include "fc_deadline.h"

namespace {

constexpr uint32_t kPeriod = 2160000;  // 10 ms of a 216 MHz core, in instructions

/// One period as the timed loop feeds it: raw 32-bit counter readings at start, output, end.
struct Feed {
    fc_deadline_t m{};
    explicit Feed(uint32_t counter_at_init) { fc_deadline_init(&m, kPeriod, counter_at_init); }
    int period(uint32_t k, uint32_t raw_start, uint32_t latency, uint32_t busy, uint32_t tail) {
        const uint64_t start = fc_deadline_time(&m, raw_start);
        const uint64_t output = fc_deadline_time(&m, raw_start + busy);
        const uint64_t end = fc_deadline_time(&m, raw_start + busy + tail);
        return fc_deadline_record(&m, k, start, latency, output, end);
    }
};

}  // namespace

TEST_CASE("deadline monitor: periods on time: no overrun, the figures of each kind") {
    Feed f(0);
    for (uint32_t k = 0; k < 10; ++k) CHECK(f.period(k, 100 + k * kPeriod + (k % 2) * 40, (k % 2) * 40, 1880 + k, 500) == 0);
    CHECK(f.m.periods == 10);
    CHECK(f.m.overruns == 0);
    CHECK(f.m.late_starts == 0);
    CHECK(f.m.missed_ticks == 0);
    CHECK(f.m.busy_min == 1880);
    CHECK(f.m.busy_max == 1889);
    CHECK(f.m.latency_min == 0);
    CHECK(f.m.latency_max == 40);
    CHECK(f.m.response_max == 40 + 1889);
    CHECK(f.m.spacing_min == kPeriod);
    CHECK(f.m.spacing_max == kPeriod);
}

TEST_CASE("deadline monitor: an output just past the next tick is an overrun; the next period starts late") {
    Feed f(0);
    CHECK(f.period(0, 0, 0, 1880, 500) == 0);
    CHECK(f.period(1, kPeriod, 0, kPeriod, 0) == 0);  // output exactly at the next tick: in time
    CHECK(f.m.overruns == 0);
    CHECK(f.period(2, 2 * kPeriod, 0, kPeriod + 1, 500) != 0);
    CHECK(f.m.overruns == 1);
    CHECK(f.m.first_overrun_k == 2);
    CHECK(f.m.first_overrun_response == kPeriod + 1);
    // Period 3's tick came at 3T, while period 2 ran until 3T + 501: a late start, not a missed tick.
    const uint32_t late = 501;
    CHECK(f.period(3, 3 * kPeriod + late, late, 1880, 500) == 0);
    CHECK(f.m.late_starts == 1);
    CHECK(f.m.missed_ticks == 0);
    CHECK(f.m.consecutive_overruns_max == 1);
    CHECK(f.m.consecutive_overruns == 0);
}

TEST_CASE("deadline monitor: a tick lost inside a 2.5-period overrun is counted as missed") {
    Feed f(0);
    CHECK(f.period(0, 0, 0, 1880, 500) == 0);
    CHECK(f.period(1, kPeriod, 0, 5 * kPeriod / 2, 500) != 0);
    // Ticks at 2T and 3T both fell inside it; the pended interrupt starts period 2 at
    // 3.5T + 500, and the timer reports 0.5T + 500 since its last tick, 3T.
    const uint32_t start = kPeriod + 5 * kPeriod / 2 + 500;
    CHECK(f.period(2, start, start - 3 * kPeriod, 1880, 500) == 0);
    CHECK(f.m.missed_ticks == 1);
    CHECK(f.m.late_starts == 1);
    CHECK(f.m.overruns == 1);
    CHECK(f.m.spacing_max == 2 * kPeriod);
}

TEST_CASE("deadline monitor: consecutive overruns are counted as a run") {
    Feed f(0);
    for (uint32_t k = 0; k < 3; ++k) CHECK(f.period(k, k * kPeriod, 0, kPeriod + 10, 0) != 0);
    CHECK(f.period(3, 3 * kPeriod + 10, 10, 100, 0) == 0);
    CHECK(f.m.overruns == 3);
    CHECK(f.m.consecutive_overruns_max == 3);
    CHECK(f.m.consecutive_overruns == 0);
}

TEST_CASE("deadline monitor: the time base runs on across the 32-bit counter's wrap") {
    const uint32_t near_wrap = UINT32_MAX - kPeriod / 2;  // wraps inside the first period
    Feed f(near_wrap);
    for (uint32_t k = 0; k < 5; ++k) CHECK(f.period(k, near_wrap + 1000 + k * kPeriod, 0, 1880, 500) == 0);
    CHECK(f.m.now == 1000 + 4 * static_cast<uint64_t>(kPeriod) + 1880 + 500);
    CHECK(f.m.spacing_min == kPeriod);
    CHECK(f.m.spacing_max == kPeriod);
    CHECK(f.m.missed_ticks == 0);
    CHECK(f.m.overruns == 0);
}
