// Fixed-capacity history of the last Capacity values, newest first. The controller keeps
// its delayed inputs, predicted disturbances and past predictions in these (MODEL.md 3f).
//
// Layout: pushing moves the head one slot down, so ages 0, 1, 2, ... sit at ascending
// addresses until the physical end of the array, then continue at slot 0. A window of the
// newest `count` values is therefore at most two contiguous runs, which is what the
// delay-horizon sum walks (no index arithmetic per element, same work at every step).
#pragma once

namespace dpc {

template <typename T, int Capacity>
class RingBuffer {  // NOLINT(bugprone-reserved-identifier,cert-dcl37-c,cert-dcl51-cpp): the name is the index of the implicit copy of an array member, which clang-tidy 14 reports as declared here
    static_assert(Capacity >= 1, "ring buffer capacity must be at least 1");

public:
    static constexpr int capacity = Capacity;

    /// The newest-first window of `count` values as two contiguous runs.
    struct Window {
        const T *first;   ///< ages 0 .. first_count - 1
        int first_count;
        const T *second;  ///< ages first_count .. count - 1
        int second_count;
    };

    /// Every slot holds `value`, as if it had been pushed Capacity times.
    void fill(const T &value) {
        for (int i = 0; i < Capacity; ++i) data_[i] = value;
        head_ = 0;
    }

    /// Real-time: O(1).
    void push(const T &value) {
        head_ = (head_ == 0) ? Capacity - 1 : head_ - 1;
        data_[head_] = value;
    }

    /// The value pushed `age` pushes ago (0 = newest). Total: ages wrap modulo Capacity,
    /// so no argument can index outside the storage. Real-time: O(1).
    const T &newest(int age) const {
        const unsigned a = static_cast<unsigned>(age) % static_cast<unsigned>(Capacity);
        unsigned idx = static_cast<unsigned>(head_) + a;
        if (idx >= static_cast<unsigned>(Capacity)) idx -= static_cast<unsigned>(Capacity);
        return data_[idx];
    }

    /// Newest-first window of min(count, Capacity) values (count < 0 gives an empty one).
    Window window(int count) const {
        count = count < 0 ? 0 : (count > Capacity ? Capacity : count);
        const int run = Capacity - head_;
        const int first_count = count < run ? count : run;
        return Window{data_ + head_, first_count, data_, count - first_count};
    }

    /// Every value v becomes f(v), ages unchanged (a design switch re-forms a history).
    template <typename F>
    void transform_each(F &&f) {
        for (T &v : data_) v = f(static_cast<const T &>(v));
    }

private:
    T data_[Capacity];
    int head_ = 0;
};

}  // namespace dpc
