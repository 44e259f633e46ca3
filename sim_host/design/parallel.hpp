// Runs task(i) for i = 0 .. count-1 on up to `threads` threads (the caller's included).
// Tasks must be independent; each writes only its own slot of the caller's results.
#pragma once

#include <algorithm>
#include <atomic>
#include <thread>
#include <vector>

namespace dpc::design {

template <typename Task>
void parallel_for(int count, int threads, const Task &task) {
    std::atomic_int next{0};
    auto work = [&]() {
        for (int i = next++; i < count; i = next++) task(i);
    };
    std::vector<std::thread> workers;
    for (int t = 1; t < std::min(std::max(1, threads), count); ++t) workers.emplace_back(work);
    work();
    for (std::thread &w : workers) w.join();
}

}  // namespace dpc::design
