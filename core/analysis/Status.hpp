#pragma once
/// @file Status.hpp
/// How an analysis ended. One enum for every result struct (FrfResult, FreeResponse,
/// ComfortResult, SweepResult, …): the core compares values, never text. The snake_case
/// spelling (statusText) exists only at the CLI/JSON boundary; statusSentence is what a user
/// reads in the GUI and the report.

#include <array>
#include <optional>
#include <string_view>

namespace isolab {

enum class Status {
    Ok,
    Cancelled,          ///< Progress::cancel was set
    Timeout,            ///< the wall-clock guard ended the computation
    Escaped,            ///< the motion left the potential well
    Unstable,           ///< no stable operating point to analyse about (or to start from)
    NotConverged,       ///< an iteration (steady state, Newton, continuation) did not converge
    Unbounded,          ///< HB: the branch never turns back inside the range (SPEC §1.4)
    Failed,             ///< the computation threw or the integrator gave up; see the reason
    Invalid,            ///< the design could not be built
    Indifferent,        ///< F = 0 over an interval: infinite period (SPEC §1.2)
    NoStablePoint,      ///< a study found no stable value at all
    NoRandomExcitation, ///< comfort needs excitation.random
    BadAmplitude,       ///< an amplitude <= 0 was asked for
    Infeasible,         ///< an optimisation found no point meeting every constraint
};

/// Every value, in declaration order (for round-trip tests and the help).
inline constexpr std::array kAllStatuses{
    Status::Ok,          Status::Cancelled,        Status::Timeout,       Status::Escaped,
    Status::Unstable,    Status::NotConverged,     Status::Unbounded,     Status::Failed,
    Status::Invalid,     Status::Indifferent,      Status::NoStablePoint, Status::NoRandomExcitation, Status::BadAmplitude,
    Status::Infeasible};

/// The one spelling of a status in JSON and CLI output: snake_case ("ok", "not_converged").
const char* statusText(Status s);
/// The inverse of statusText; nullopt for a text that names no status.
std::optional<Status> statusFromText(std::string_view text);
/// A short phrase for people ("cancelled", "the motion escaped the well").
const char* statusSentence(Status s);

} // namespace isolab
