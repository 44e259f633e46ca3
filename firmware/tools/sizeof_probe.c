/* Objects whose only content is their size. The size report reads sizeof(dpc_t) and its
 * companions from this object with `nm -S`, so the figure comes from the target compiler
 * at the configured capacity, without running anything on the target. */
#include <stddef.h>

#include "dpc/dpc.h"

/* Its members exist only for offsetof below: never read, by design. */
/* cppcheck-suppress unusedStructMember */
struct dpc_alignment_probe { char before; dpc_t controller; };

const unsigned char dpc_sizeof_dpc_t[sizeof(dpc_t)] = {0};
const unsigned char dpc_sizeof_dpc_config_t[sizeof(dpc_config_t)] = {0};
const unsigned char dpc_sizeof_dpc_telemetry_t[sizeof(dpc_telemetry_t)] = {0};
const unsigned char dpc_sizeof_dpc_constants_t[sizeof(dpc_constants_t)] = {0};
const unsigned char dpc_sizeof_dpc_state_t[sizeof(dpc_state_t)] = {0};
const unsigned char dpc_alignof_dpc_t[offsetof(struct dpc_alignment_probe, controller)] = {0};
