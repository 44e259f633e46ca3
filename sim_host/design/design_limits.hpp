// The ranges the design engine works in, in one place. Two ranges, on purpose:
//   a design's range: what a design file and the analyses (closed_loop, frequency_response,
//     margins) accept, the widest any libdpc build takes: delay_steps is a uint16_t in the
//     C API (1..65535) and DPC_MAX_ORDER may be built up to 16 (the top CMakeLists.txt);
//   a run's capacity: the simulations of a design (design_run.hpp: tracking, step
//     responses) build a core Controller and a plant whose histories are fixed arrays of
//     this many samples, allocated and zeroed per run, thousands of runs per search: 34 kB
//     a run here, 8 MB at the design range, for delays no design here comes near (h = 30).
//     A design beyond it cannot be run: its run fails, which the tracking measure reports
//     as diverged.
#pragma once

namespace dpc::design {

constexpr int kDesignMaxDelay = 65535;  ///< [samples] delay_steps of a design (the C API's uint16_t)
constexpr int kDesignMaxOrder = 16;     ///< predictor order r of a design (the largest DPC_MAX_ORDER)

constexpr int kRunCapacity = 256;  ///< [samples] the longest true delay a run takes
constexpr int kRunMaxOrder = 8;    ///< the highest predictor order a run is built for

}  // namespace dpc::design
