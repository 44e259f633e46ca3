/* Log lines shared by the loop's reports (see fc_log.h). */
#include "fc_log.h"

#include "hal/fmt.h"
#include "hal/hal.h"

void fc_log_min_max_mean(const char *label, const char *unit, uint32_t min, uint32_t max, uint64_t sum,
                         uint32_t n)
{
    char line[160];
    fmt_t f;
    fmt_init(&f, line, sizeof line);
    fmt_str(&f, label);
    fmt_str(&f, " [");
    fmt_str(&f, unit);
    fmt_str(&f, "] min ");
    fmt_u32(&f, n != 0u ? min : 0u);
    fmt_str(&f, " max ");
    fmt_u32(&f, max);
    fmt_str(&f, " mean ");
    fmt_u32(&f, n != 0u ? (uint32_t)(sum / n) : 0u);
    hal_log(line);
}
