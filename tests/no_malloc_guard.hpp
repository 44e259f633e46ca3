// Arms Eigen's heap check in every build type. Include before any Eigen header.
#pragma once

#include <stdexcept>

#define EIGEN_RUNTIME_NO_MALLOC

/// Thrown by any failed Eigen check, among them a heap allocation while
/// set_is_malloc_allowed(false) is in force.
struct EigenCheckFailed : std::runtime_error {
    using std::runtime_error::runtime_error;
};

// Eigen's own assert compiles away under NDEBUG; this one always checks.
#define eigen_assert(x) \
    do { \
        if (!static_cast<bool>(x)) throw EigenCheckFailed("eigen_assert failed: " #x); \
    } while (false)
