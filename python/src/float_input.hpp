// What the module accepts where the C API takes float: a float32 array is taken as it is; any
// other real array (float64, integers, lists of numbers) only when every value is exactly a
// float32 (NaN and +-Inf included), so that nothing is rounded behind the caller's back. The
// shape must be the one asked for and a numpy array must be C-contiguous; every refusal
// names the argument.
#pragma once

#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <initializer_list>
#include <string>
#include <vector>

#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>

namespace dpc::python {

namespace py = pybind11;

/// The shape of an argument: rank 0 (a scalar), 1 or 2. A value, safe to keep in a lambda
/// (an initializer_list would point into its caller's frame).
struct Shape {
    std::size_t rank = 0;
    py::ssize_t dims[2] = {0, 0};
    Shape(std::initializer_list<py::ssize_t> d) : rank(d.size() < 2 ? d.size() : 2) {
        std::copy_n(d.begin(), rank, dims);
    }
    std::vector<py::ssize_t> vector() const { return {dims, dims + rank}; }
};

/// Reads `value` into out[0 .. product(shape)). Raises ValueError (shape, contiguity, a
/// value that is not exactly a float32) or TypeError (a dtype that is not a real number),
/// naming `name`; on error `out` is not written.
void read_floats(py::handle value, const char *name, Shape shape, float *out);

/// One float by the same rule.
float read_float(py::handle value, const char *name);

/// A whole number in [0, max]: ValueError or TypeError naming `name` otherwise.
std::uint32_t read_count(py::handle value, const char *name, std::uint32_t max);

/// A new float32 array of `shape`, a copy of data.
py::array_t<float> float_array(const float *data, Shape shape);

/// A writable float32 array of `shape` over data, which `owner` keeps alive.
py::array_t<float> float_view(float *data, Shape shape, py::handle owner);

}  // namespace dpc::python
