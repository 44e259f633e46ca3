/* Log lines shared by the loop's reports. C99. */
#ifndef FC_LOG_H
#define FC_LOG_H

#include <stdint.h>

#ifdef __cplusplus
extern "C" {
#endif

/** "<label> [<unit>] min <min> max <max> mean <sum / n>"; min and mean are 0 when n is 0. */
void fc_log_min_max_mean(const char *label, const char *unit, uint32_t min, uint32_t max, uint64_t sum,
                         uint32_t n);

#ifdef __cplusplus
}
#endif

#endif /* FC_LOG_H */
