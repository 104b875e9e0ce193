#include "model/RandomExcitation.hpp"

#include "model/Design.hpp"
#include "model/DesignFields.hpp"

#include <cmath>
#include <cstdio>

namespace isolab {
namespace {
std::string g(double v) {
    char buf[32];
    std::snprintf(buf, sizeof buf, "%.6g", v);
    return buf;
}
} // namespace

void validateRandomExcitation(const RandomExcitation& r, const std::string& path) {
    const std::string psd = path + ".psd";
    const std::string where = r.csvFile.empty() ? psd : path + ".csv";
    if (r.psd.size() < 2)
        throw DesignError(where, "a spectrum needs at least 2 points [f_hz, S], got " +
                                     std::to_string(r.psd.size()));
    for (std::size_t i = 0; i < r.psd.size(); ++i) {
        const std::string p = r.csvFile.empty() ? psd + "[" + std::to_string(i) + "]"
                                                : where + " (point " + std::to_string(i + 1) + ")";
        const double f = r.psd[i][0], s = r.psd[i][1];
        if (!std::isfinite(f) || !(f > 0))
            throw DesignError(r.csvFile.empty() ? p + "[0]" : p,
                              "the frequency must be positive, got " + g(f));
        if (!std::isfinite(s) || !(s > 0))
            throw DesignError(r.csvFile.empty() ? p + "[1]" : p,
                              "the PSD value must be positive (log-log interpolation), got " + g(s));
        if (i > 0 && !(f > r.psd[i - 1][0]))
            throw DesignError(r.csvFile.empty() ? p + "[0]" : p,
                              "frequencies must increase from one point to the next, got " + g(f) +
                                  " after " + g(r.psd[i - 1][0]));
    }
    // Duration and seed: their bounds are rows of the table of design-level fields.
    Design holder;
    holder.excitation.random = r;
    for (const DesignField& f : designFields())
        if (f.section() == kRandomSection)
            if (const std::string problem = fieldProblem(f, holder); !problem.empty())
                throw DesignError(path + "." + f.key(), problem);
}

} // namespace isolab
