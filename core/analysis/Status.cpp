#include "analysis/Status.hpp"

namespace isolab {
namespace {

struct StatusRow {
    Status status;
    const char* text;
    const char* sentence;
};

// One row per status: the spelling and the phrase live together, so they cannot drift apart.
constexpr std::array<StatusRow, kAllStatuses.size()> kRows{{
    {Status::Ok, "ok", "ok"},
    {Status::Cancelled, "cancelled", "cancelled"},
    {Status::Timeout, "timeout", "stopped: took longer than the time limit"},
    {Status::Escaped, "escaped", "the motion escaped the potential well"},
    {Status::Unstable, "unstable", "no stable operating point"},
    {Status::NotConverged, "not_converged", "did not converge"},
    {Status::Unbounded, "unbounded", "the branch does not turn back inside the range"},
    {Status::Failed, "failed", "the computation failed"},
    {Status::Invalid, "invalid", "invalid design"},
    {Status::Indifferent, "indifferent", "indifferent equilibrium: the period is infinite"},
    {Status::NoStablePoint, "no_stable_point", "no value gives a stable operating point"},
    {Status::NoRandomExcitation, "no_random_excitation", "no random excitation"},
    {Status::BadAmplitude, "bad_amplitude", "the amplitude must be positive"},
    {Status::Infeasible, "infeasible", "no point meets every constraint"},
}};

const StatusRow& row(Status s) {
    for (const auto& r : kRows)
        if (r.status == s)
            return r;
    return kRows[0]; // unreachable: every enumerator has a row (the round-trip test checks)
}

} // namespace

const char* statusText(Status s) { return row(s).text; }

const char* statusSentence(Status s) { return row(s).sentence; }

std::optional<Status> statusFromText(std::string_view text) {
    for (const auto& r : kRows)
        if (std::string_view(r.text) == text)
            return r.status;
    return std::nullopt;
}

} // namespace isolab
