#include "analysis/Dynamics.hpp"
namespace isolab {
FreeResponse freeResponse(const Model&, const StaticResult&, double, double, int,
                          const Progress&) {
    FreeResponse r;
    r.status = "not available";
    r.reason = "free response not implemented yet";
    return r;
}
} // namespace isolab
