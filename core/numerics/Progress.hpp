#pragma once
/// @file Progress.hpp
/// Progress reporting and cooperative cancellation for long computations.

#include <atomic>
#include <functional>

namespace isolab {

/// Passed by value to long computations. Both members may be empty.
struct Progress {
    /// Called with a fraction in [0, 1]; may be called from a worker thread.
    std::function<void(double)> report;
    /// When set and true, the computation stops soon and returns a "cancelled" status.
    const std::atomic<bool>* cancel = nullptr;

    bool cancelled() const { return cancel && cancel->load(std::memory_order_relaxed); }
    void operator()(double fraction) const {
        if (report)
            report(fraction);
    }
};

} // namespace isolab
