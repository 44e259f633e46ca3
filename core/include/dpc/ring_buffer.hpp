// Fixed-capacity histories of the last Capacity values, newest first. The controller keeps
// its delayed inputs, horizon inputs and past predictions in these (MODEL.md 3f).
//
// Layout: pushing moves the head one slot down, so ages 0, 1, 2, ... sit at ascending
// addresses until the physical end of the array, then continue at slot 0. A window of the
// newest `count` values is therefore at most two contiguous runs, which is what the
// delay-horizon sum walks (no index arithmetic per element, same work at every step).
//
// RingIndex is where the values sit, apart from the values: histories that are always pushed
// together (the controller's three) share one, so that a step computes the slot of an age,
// and moves the head, once for all of them. RingView reads one history through an index;
// RingBuffer is a history with its own.
#pragma once

namespace dpc {

template <int Capacity>
class RingIndex {
    static_assert(Capacity >= 1, "ring buffer capacity must be at least 1");

public:
    /// The slot of the value pushed `age` pushes ago (0 = newest), 0 <= age < Capacity. Total:
    /// any other age reads the newest value, so no argument can index outside the storage
    /// (a test and a select rather than a division by a Capacity that is not a power of two).
    /// Real-time: O(1).
    int slot(int age) const {
        const unsigned a = static_cast<unsigned>(age) < static_cast<unsigned>(Capacity) ? static_cast<unsigned>(age) : 0u;
        unsigned idx = static_cast<unsigned>(head_) + a;
        if (idx >= static_cast<unsigned>(Capacity)) idx -= static_cast<unsigned>(Capacity);
        return static_cast<int>(idx);
    }
    /// The slot that the next push writes (the oldest value's until then). Real-time: O(1).
    int spare() const { return (head_ == 0) ? Capacity - 1 : head_ - 1; }
    /// The spare slot becomes the newest. Real-time: O(1).
    void advance() { head_ = spare(); }
    void reset() { head_ = 0; }
    int head() const { return head_; }

private:
    int head_ = 0;
};

/// One history read through an index (a pointer and an int: pass it by value).
template <typename T, int Capacity>
struct RingView {
    /// The newest-first window of `count` values as two contiguous runs.
    struct Window {
        const T *first;   ///< ages 0 .. first_count - 1
        int first_count;
        const T *second;  ///< ages first_count .. count - 1
        int second_count;
    };

    const T *data;
    RingIndex<Capacity> index;

    const T &newest(int age) const { return data[index.slot(age)]; }

    /// Newest-first window of min(count, Capacity) values (count < 0 gives an empty one).
    Window window(int count) const {
        count = count < 0 ? 0 : (count > Capacity ? Capacity : count);
        const int run = Capacity - index.head();
        const int first_count = count < run ? count : run;
        return Window{data + index.head(), first_count, data, count - first_count};
    }
};

template <typename T, int Capacity>
class RingBuffer {  // NOLINT(bugprone-reserved-identifier,cert-dcl37-c,cert-dcl51-cpp): the name is the index of the implicit copy of an array member, which clang-tidy 14 reports as declared here
public:
    static constexpr int capacity = Capacity;
    using View = RingView<T, Capacity>;
    using Window = typename View::Window;

    /// Every slot holds `value`, as if it had been pushed Capacity times.
    void fill(const T &value) {
        for (int i = 0; i < Capacity; ++i) data_[i] = value;
        index_.reset();
    }

    /// Real-time: O(1).
    void push(const T &value) {
        index_.advance();
        data_[index_.head()] = value;
    }

    /// The value pushed `age` pushes ago (0 = newest; see RingIndex::slot). Real-time: O(1).
    const T &newest(int age) const { return data_[index_.slot(age)]; }

    /// Newest-first window of min(count, Capacity) values (count < 0 gives an empty one).
    Window window(int count) const { return view().window(count); }

    View view() const { return View{data_, index_}; }

private:
    T data_[Capacity];
    RingIndex<Capacity> index_;
};

}  // namespace dpc
