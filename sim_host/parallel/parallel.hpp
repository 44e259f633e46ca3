// Runs task(i) for i = 0 .. count-1 on up to `threads` threads (the caller's included; 0 or
// less: one per core). Tasks must be independent; each writes only its own slot of the
// caller's results, so that the results do not depend on the scheduling. The host tools'
// one thread pool: the design engine's and the campaign's.
#pragma once

#include <algorithm>
#include <atomic>
#include <thread>
#include <vector>

namespace dpc {

template <typename Task>
void parallel_for(int count, int threads, const Task &task) {
    std::atomic_int next{0};
    auto work = [&]() {
        for (int i = next++; i < count; i = next++) task(i);
    };
    if (threads <= 0) threads = static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
    std::vector<std::thread> workers;
    for (int t = 1; t < std::min(threads, count); ++t) workers.emplace_back(work);
    work();
    for (std::thread &w : workers) w.join();
}

}  // namespace dpc
