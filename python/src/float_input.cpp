#include "float_input.hpp"

#include <cmath>
#include <cstring>
#include <limits>
#include <vector>

namespace dpc::python {

namespace {

std::string shape_text(const py::ssize_t *dims, std::size_t n) {
    std::string s = "(";
    for (std::size_t i = 0; i < n; ++i) s += (i ? ", " : "") + std::to_string(dims[i]);
    return s + (n == 1 ? ",)" : ")");
}

std::string shape_text(const Shape &shape) { return shape_text(shape.dims, shape.rank); }

/// Is the double d exactly a float32? NaN counts as one (it stays NaN, and the C API
/// rejects it by name).
bool exact_float(double d) {
    if (std::isnan(d) || std::isinf(d)) return true;
    if (std::fabs(d) > static_cast<double>(std::numeric_limits<float>::max())) return false;
    return static_cast<double>(static_cast<float>(d)) == d;
}

[[noreturn]] void inexact(const char *name, py::ssize_t index, const std::string &value) {
    throw py::value_error(std::string(name) + ": element " + std::to_string(index) + " = " + value +
                          " is not exactly a float32; round it on purpose with numpy.float32()");
}

template <typename Int>
void read_integers(const py::array &arr, const char *name, py::ssize_t n, float *tmp) {
    const auto ints = py::array_t<Int, py::array::c_style | py::array::forcecast>::ensure(arr);
    const Int *p = ints.data();
    for (py::ssize_t i = 0; i < n; ++i) {
        const float f = static_cast<float>(p[i]);
        // Exact iff converting back gives the same integer (the guard keeps the cast defined).
        const bool in_range = std::fabs(f) < 9.2e18F;
        if (!in_range || static_cast<Int>(f) != p[i]) inexact(name, i, std::to_string(p[i]));
        tmp[i] = f;
    }
}

}  // namespace

void read_floats(py::handle value, const char *name, Shape shape, float *out) {
    py::array arr;
    if (py::isinstance<py::array>(value)) {
        arr = py::reinterpret_borrow<py::array>(value);
        if (!(arr.flags() & py::array::c_style))
            throw py::value_error(std::string(name) + ": expected a C-contiguous array of shape " + shape_text(shape) +
                                  "; pass numpy.ascontiguousarray(" + name + ")");
    } else {
        arr = py::array::ensure(value);
        if (!arr) {
            PyErr_Clear();
            throw py::type_error(std::string(name) + ": expected an array of shape " + shape_text(shape));
        }
    }
    const char kind = arr.dtype().kind();
    if (kind != 'f' && kind != 'i' && kind != 'u')
        throw py::type_error(std::string(name) + ": expected real numbers (float32, or values exactly float32), got dtype " +
                             std::string(py::str(arr.dtype())));
    const bool shape_ok = static_cast<std::size_t>(arr.ndim()) == shape.rank &&
                          std::equal(shape.dims, shape.dims + shape.rank, arr.shape());
    if (!shape_ok)
        throw py::value_error(std::string(name) + ": expected shape " + shape_text(shape) + ", got " +
                              shape_text(arr.shape(), static_cast<std::size_t>(arr.ndim())));
    const py::ssize_t n = arr.size();
    if (kind == 'f' && arr.itemsize() == 4) {
        std::memcpy(out, arr.data(), static_cast<std::size_t>(n) * sizeof(float));
        return;
    }
    std::vector<float> tmp(static_cast<std::size_t>(n));
    if (kind == 'i') {
        read_integers<std::int64_t>(arr, name, n, tmp.data());
    } else if (kind == 'u') {
        read_integers<std::uint64_t>(arr, name, n, tmp.data());
    } else {
        // float16 and float64 widen to double exactly; longer floats are refused, not guessed.
        if (arr.itemsize() > 8)
            throw py::type_error(std::string(name) + ": expected float32 or float64, got dtype " +
                                 std::string(py::str(arr.dtype())));
        const auto doubles = py::array_t<double, py::array::c_style | py::array::forcecast>::ensure(arr);
        const double *p = doubles.data();
        for (py::ssize_t i = 0; i < n; ++i) {
            if (!exact_float(p[i])) inexact(name, i, std::string(py::repr(py::float_(p[i]))));
            tmp[static_cast<std::size_t>(i)] = static_cast<float>(p[i]);
        }
    }
    std::memcpy(out, tmp.data(), tmp.size() * sizeof(float));
}

float read_float(py::handle value, const char *name) {
    float f = 0.0F;
    if (py::isinstance<py::bool_>(value)) throw py::type_error(std::string(name) + ": expected a number, got a bool");
    read_floats(value, name, {}, &f);
    return f;
}

std::uint32_t read_count(py::handle value, const char *name, std::uint32_t max) {
    PyObject *index = py::isinstance<py::bool_>(value) ? nullptr : PyNumber_Index(value.ptr());
    if (index == nullptr) {
        PyErr_Clear();
        throw py::type_error(std::string(name) + ": expected an int, got " +
                             std::string(py::str(py::type::handle_of(value).attr("__name__"))));
    }
    const py::int_ whole = py::reinterpret_steal<py::int_>(index);
    const bool in_range = whole >= py::int_(0) && whole <= py::int_(max);
    if (!in_range)
        throw py::value_error(std::string(name) + ": expected 0 <= " + name + " <= " + std::to_string(max) + ", got " +
                              std::string(py::str(py::handle(whole))));
    return whole.cast<std::uint32_t>();
}

py::array_t<float> float_array(const float *data, Shape shape) {
    py::array_t<float> a{shape.vector()};
    std::memcpy(a.mutable_data(), data, static_cast<std::size_t>(a.size()) * sizeof(float));
    return a;
}

py::array_t<float> float_view(float *data, Shape shape, py::handle owner) {
    return py::array_t<float>(shape.vector(), data, owner);
}

}  // namespace dpc::python
