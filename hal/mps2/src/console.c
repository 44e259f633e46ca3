/* The console half of hal.h on mps2: lines and the exit status go through semihosting. */
#include "hal/hal.h"
#include "hal_mps2/semihosting.h"

void hal_log(const char *line)
{
    semihosting_write0(line != 0 ? line : "(null)");
    semihosting_write0("\n");
}

void hal_exit(int status)
{
    semihosting_exit(status);
}
