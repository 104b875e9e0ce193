// Stepped-sine time-domain transmissibility (placeholder until the integrator lands).
#include "analysis/Dynamics.hpp"

namespace isolab {

FrfResult timeFrf(const Model&, const StaticResult&, const FrfOptions&, const Progress&) {
    FrfResult r;
    r.method = FrfMethod::Time;
    r.status = "not available";
    r.reason = "time-domain FRF not implemented yet";
    return r;
}

FreeResponse freeResponse(const Model&, const StaticResult&, double, double, int,
                          const Progress&) {
    FreeResponse r;
    r.status = "not available";
    r.reason = "free response not implemented yet";
    return r;
}

} // namespace isolab
