/* The deadline monitor (see fc_deadline.h). */
#include "fc_deadline.h"

#include "fc_log.h"

#include "hal/fmt.h"
#include "hal/hal.h"

void fc_deadline_init(fc_deadline_t *m, uint32_t period, uint32_t counter_now)
{
    const fc_deadline_t zero = {0};
    *m = zero;
    m->period = period;
    m->last_raw = counter_now;
    m->latency_min = UINT32_MAX;
    m->busy_min = UINT32_MAX;
    m->spacing_min = UINT32_MAX;
}

uint64_t fc_deadline_time(fc_deadline_t *m, uint32_t counter_raw)
{
    m->now += (uint32_t)(counter_raw - m->last_raw); /* modulo 2^32: right across a wrap */
    m->last_raw = counter_raw;
    return m->now;
}

static uint32_t min_u32(uint32_t a, uint32_t b) { return a < b ? a : b; }
static uint32_t max_u32(uint32_t a, uint32_t b) { return a > b ? a : b; }

static void record_tick(fc_deadline_t *m, uint64_t tick)
{
    if (m->periods != 0u) {
        /* Whole periods since the previous tick, rounded: more than one leaves missed ticks. */
        const uint64_t spacing = tick - m->last_tick;
        m->spacing_min = min_u32(m->spacing_min, (uint32_t)spacing);
        m->spacing_max = max_u32(m->spacing_max, (uint32_t)spacing);
        const uint64_t periods = (spacing + m->period / 2u) / m->period;
        if (periods > 1u) m->missed_ticks += (uint32_t)(periods - 1u);
        if (tick < m->last_end) ++m->late_starts;
    }
    m->last_tick = tick;
}

int fc_deadline_record(fc_deadline_t *m, uint32_t k, uint64_t start, uint32_t latency, uint64_t output,
                       uint64_t end)
{
    const uint64_t tick = start - latency;
    record_tick(m, tick);
    const uint32_t busy = (uint32_t)(output - start);
    const uint32_t response = (uint32_t)(output - tick);
    m->latency_min = min_u32(m->latency_min, latency);
    m->latency_max = max_u32(m->latency_max, latency);
    m->latency_sum += latency;
    m->busy_min = min_u32(m->busy_min, busy);
    m->busy_max = max_u32(m->busy_max, busy);
    m->busy_sum += busy;
    m->response_max = max_u32(m->response_max, response);
    m->last_end = end;
    ++m->periods;
    const int overrun = response > m->period;
    if (overrun) {
        if (m->overruns++ == 0u) {
            m->first_overrun_k = k;
            m->first_overrun_response = response;
        }
        ++m->consecutive_overruns;
        m->consecutive_overruns_max = max_u32(m->consecutive_overruns_max, m->consecutive_overruns);
    } else {
        m->consecutive_overruns = 0u;
    }
    return overrun;
}

/* part / whole as a percentage with two decimals, "12.34%". */
static void fmt_percent(fmt_t *f, uint64_t part, uint64_t whole)
{
    const uint64_t hundredths = whole != 0u ? (part * 10000u + whole / 2u) / whole : 0u;
    fmt_u32(f, (uint32_t)(hundredths / 100u));
    fmt_char(f, '.');
    fmt_u32_width(f, (uint32_t)(hundredths % 100u), 2);
    fmt_char(f, '%');
}

void fc_deadline_report(const fc_deadline_t *m, const char *unit, uint32_t clock_mhz)
{
    char line[160];
    fmt_t f;
    fmt_init(&f, line, sizeof line);
    fmt_str(&f, "deadline periods ");
    fmt_u32(&f, m->periods);
    fmt_str(&f, " overruns ");
    fmt_u32(&f, m->overruns);
    fmt_str(&f, " consecutive_max ");
    fmt_u32(&f, m->consecutive_overruns_max);
    fmt_str(&f, " late_starts ");
    fmt_u32(&f, m->late_starts);
    fmt_str(&f, " missed_ticks ");
    fmt_u32(&f, m->missed_ticks);
    hal_log(line);

    fc_log_min_max_mean("deadline busy (start to output)", unit, m->busy_min, m->busy_max, m->busy_sum, m->periods);
    fc_log_min_max_mean("deadline latency (tick to start)", unit, m->latency_min, m->latency_max, m->latency_sum,
                     m->periods);

    fmt_init(&f, line, sizeof line);
    fmt_str(&f, "deadline tick spacing min ");
    fmt_u32(&f, m->periods > 1u ? m->spacing_min : 0u);
    fmt_str(&f, " max ");
    fmt_u32(&f, m->spacing_max);
    hal_log(line);

    fmt_init(&f, line, sizeof line);
    fmt_str(&f, "deadline worst response (tick to output) ");
    fmt_u32(&f, m->response_max);
    fmt_str(&f, " of period ");
    fmt_u32(&f, m->period);
    fmt_str(&f, " [");
    fmt_str(&f, unit);
    fmt_str(&f, "]");
    hal_log(line);

    fmt_init(&f, line, sizeof line);
    fmt_str(&f, "deadline cpu share at 100 Hz, ");
    fmt_u32(&f, clock_mhz);
    fmt_str(&f, " MHz: mean ");
    fmt_percent(&f, m->periods != 0u ? m->busy_sum / m->periods : 0u, m->period);
    fmt_str(&f, " worst ");
    fmt_percent(&f, m->busy_max, m->period);
    hal_log(line);

    if (m->overruns != 0u) {
        fmt_init(&f, line, sizeof line);
        fmt_str(&f, "deadline first overrun k=");
        fmt_u32(&f, m->first_overrun_k);
        fmt_str(&f, " response ");
        fmt_u32(&f, m->first_overrun_response);
        hal_log(line);
    }
}
