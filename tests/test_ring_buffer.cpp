// The ring buffer keeps exactly the last Capacity values, newest first, across wrap-around.
#include <doctest/doctest.h>

#include <cstddef>
#include <vector>

#include "dpc/ring_buffer.hpp"

using dpc::RingBuffer;

namespace {

/// Reads a window back into ages 0..count-1.
template <typename Ring>
std::vector<int> window_values(const Ring &ring, int count) {
    const typename Ring::Window w = ring.window(count);
    std::vector<int> out(w.first, w.first + w.first_count);
    out.insert(out.end(), w.second, w.second + w.second_count);
    return out;
}

}  // namespace

TEST_CASE("after n pushes the ring holds the last Capacity values, newest first, at every wrap phase") {
    constexpr int C = 5;
    RingBuffer<int, C> ring;
    ring.fill(-1);
    for (int n = 1; n <= 4 * C + 3; ++n) {
        ring.push(n);
        for (int age = 0; age < C; ++age) {
            const int expected = n - age >= 1 ? n - age : -1;
            CHECK(ring.newest(age) == expected);
        }
        for (int count = 0; count <= C; ++count) {
            const std::vector<int> w = window_values(ring, count);
            REQUIRE(static_cast<int>(w.size()) == count);
            for (int age = 0; age < count; ++age) CHECK(w[static_cast<std::size_t>(age)] == ring.newest(age));
        }
    }
}

TEST_CASE("a window splits into two runs exactly when it crosses the physical end") {
    RingBuffer<int, 4> ring;
    ring.fill(0);
    ring.push(1);  // head at slot 3: one value before the wrap
    const auto w = ring.window(4);
    CHECK(w.first_count == 1);
    CHECK(w.second_count == 3);
    ring.push(2);
    ring.push(3);
    ring.push(4);  // head back at slot 0: no split
    const auto v = ring.window(4);
    CHECK(v.first_count == 4);
    CHECK(v.second_count == 0);
}

TEST_CASE("indexing is total: an age outside the capacity reads the newest value, and windows clamp") {
    RingBuffer<int, 3> ring;
    ring.fill(0);
    for (int n = 1; n <= 3; ++n) ring.push(n);
    CHECK(ring.newest(2) == 1);
    CHECK(ring.newest(3) == 3);
    CHECK(ring.newest(7) == 3);
    CHECK(ring.newest(-1) == 3);
    CHECK(ring.window(10).first_count + ring.window(10).second_count == 3);
    CHECK(ring.window(-2).first_count + ring.window(-2).second_count == 0);
}

TEST_CASE("capacity 1 degenerates to a single latched value") {
    RingBuffer<int, 1> ring;
    ring.fill(7);
    CHECK(ring.newest(0) == 7);
    ring.push(9);
    CHECK(ring.newest(0) == 9);
    CHECK(window_values(ring, 1) == std::vector<int>{9});
}
