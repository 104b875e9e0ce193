// Design optimisation (SPEC §1.7), part 2: the search. Variables scaled to [0, 1]; a Halton
// set of starts (plus the design as given) picks the first guesses; NLopt's COBYLA does the
// constrained local search from the best few. Every evaluation is recorded, and the answer is
// the best feasible one recorded (or the least violated), whatever NLopt ends with.
#include "analysis/Optimize.hpp"

#include "model/ParamPath.hpp"

#include <nlopt.hpp>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>
#include <map>
#include <sstream>

namespace isolab {
namespace {

/// The radical inverse of i in `base` (Halton sequence).
double halton(int i, int base) {
    double f = 1, r = 0;
    for (int k = i; k > 0; k /= base) {
        f /= base;
        r += f * (k % base);
    }
    return r;
}

constexpr int kPrimes[] = {2, 3, 5, 7, 11, 13, 17, 19, 23, 29, 31, 37};

struct Record {
    std::vector<double> x; ///< scaled
    OptEvaluation e;
};

/// Whether a is a better answer than b: feasible before infeasible, then the lower objective
/// (feasible) or the smaller violation (infeasible).
bool better(const OptEvaluation& a, const OptEvaluation& b) {
    if (a.feasible != b.feasible)
        return a.feasible;
    if (a.feasible)
        return *a.objective < *b.objective;
    return a.violation < b.violation;
}

class Search {
public:
    Search(const Design& design, const OptimizeProblem& problem, const Progress& progress)
        : m_design(design), m_problem(problem), m_progress(progress),
          m_n(problem.parameters.size()) {}

    std::vector<double> values(const std::vector<double>& x) const {
        std::vector<double> v(m_n);
        for (std::size_t i = 0; i < m_n; ++i) {
            const auto& p = m_problem.parameters[i];
            v[i] = p.lo + std::clamp(x[i], 0.0, 1.0) * (p.hi - p.lo);
        }
        return v;
    }

    bool stopped() const { return m_cancelled || m_evaluations >= m_problem.maxEvaluations; }
    bool cancelled() const { return m_cancelled; }
    int evaluations() const { return m_evaluations; }
    const std::vector<Record>& records() const { return m_records; }

    /// Evaluates at scaled x (cached: NLopt asks for the objective and the constraints apart).
    const OptEvaluation& evaluate(const std::vector<double>& x) {
        if (auto it = m_cache.find(x); it != m_cache.end())
            return m_records[it->second].e;
        if (m_progress.cancelled())
            m_cancelled = true;
        Design d = m_design;
        const std::vector<double> v = values(x);
        for (std::size_t i = 0; i < m_n; ++i)
            setParameter(d, m_problem.parameters[i].path, v[i]);
        m_records.push_back({x, evaluateDesign(d, m_problem)});
        ++m_evaluations;
        m_progress(std::min(1.0, double(m_evaluations) / m_problem.maxEvaluations));
        m_cache[x] = m_records.size() - 1;
        const OptEvaluation& e = m_records.back().e;
        if (e.evaluated && !m_objectiveScale)
            m_objectiveScale = std::abs(*e.objective) > 0 ? std::abs(*e.objective) : 1.0;
        return e;
    }

    /// The objective NLopt minimises: scaled; the signed fn (fn) or a constant above
    /// everything seen (others) where it cannot be had (the constraints reject it there).
    double objective(const OptEvaluation& e) const {
        const double scale = m_objectiveScale.value_or(1.0);
        if (e.evaluated)
            return *e.objective / scale;
        if (m_problem.objective.kind == ObjectiveKind::Fn && std::isfinite(e.signedFnHz))
            return e.signedFnHz / scale;
        return 1e3;
    }

    /// g ≤ 0 when satisfied: the implicit stable operating point first, then each constraint.
    void constraints(const OptEvaluation& e, double* g) const {
        const double sf = e.signedFnHz;
        g[0] = e.evaluated         ? -std::max(sf, 0.0)
               : std::isfinite(sf) ? 1e-3 + std::max(0.0, -sf)
                                   : 1e3;
        for (std::size_t i = 0; i < e.constraints.size(); ++i)
            // Aim a tolerance inside the limit, so that COBYLA's last small miss still lands
            // on the satisfied side.
            g[i + 1] = e.constraints[i].scaled + m_problem.constraintTolerance;
    }

    /// One COBYLA run from x0 with at most `budget` evaluations; the NLopt result.
    nlopt::result local(std::vector<double> x0, int budget) {
        nlopt::opt opt(nlopt::LN_COBYLA, unsigned(m_n));
        opt.set_lower_bounds(std::vector<double>(m_n, 0.0));
        opt.set_upper_bounds(std::vector<double>(m_n, 1.0));
        opt.set_min_objective(&Search::nloptObjective, this);
        const std::vector<double> tol(m_problem.constraints.size() + 1, 0.0);
        opt.add_inequality_mconstraint(&Search::nloptConstraints, this, tol);
        opt.set_xtol_abs(m_problem.xTolerance);
        opt.set_maxeval(std::max(1, budget));
        std::vector<double> step(m_n);
        for (std::size_t i = 0; i < m_n; ++i)
            step[i] = std::max(0.02, 0.25 * std::min(x0[i], 1 - x0[i]) + 0.05);
        opt.set_initial_step(step);
        double f = 0;
        try {
            return opt.optimize(x0, f);
        } catch (const nlopt::forced_stop&) {
            return nlopt::FORCED_STOP;
        } catch (const nlopt::roundoff_limited&) {
            return nlopt::ROUNDOFF_LIMITED;
        } catch (const std::exception&) {
            return nlopt::FAILURE;
        }
    }

private:
    static double nloptObjective(unsigned n, const double* x, double*, void* data) {
        auto* s = static_cast<Search*>(data);
        if (s->m_cancelled)
            throw nlopt::forced_stop();
        const OptEvaluation& e = s->evaluate(std::vector<double>(x, x + n));
        return s->objective(e);
    }
    static void nloptConstraints(unsigned, double* g, unsigned n, const double* x, double*,
                                 void* data) {
        auto* s = static_cast<Search*>(data);
        if (s->m_cancelled)
            throw nlopt::forced_stop();
        s->constraints(s->evaluate(std::vector<double>(x, x + n)), g);
    }

    const Design& m_design;
    const OptimizeProblem& m_problem;
    const Progress& m_progress;
    std::size_t m_n;
    std::vector<Record> m_records;
    std::map<std::vector<double>, std::size_t> m_cache;
    int m_evaluations = 0;
    bool m_cancelled = false;
    std::optional<double> m_objectiveScale;
};

std::string fmt(double v) {
    std::ostringstream s;
    s.precision(6);
    s << v;
    return s.str();
}

} // namespace

OptimizeResult optimizeDesign(const Design& design, const OptimizeProblem& problem,
                              const Progress& progress) {
    const auto t0 = std::chrono::steady_clock::now();
    OptimizeResult r;
    checkProblem(design, problem);
    r.atStart = evaluateDesign(design, problem);
    const std::size_t n = problem.parameters.size();
    Search search(design, problem, progress);

    // First guesses: the design as given (when inside the bounds), then a Halton set.
    std::vector<std::vector<double>> starts;
    {
        std::vector<double> x(n);
        bool inside = true;
        for (std::size_t i = 0; i < n; ++i) {
            const auto& p = problem.parameters[i];
            const double v = getParameter(design, p.path);
            x[i] = (v - p.lo) / (p.hi - p.lo);
            inside = inside && x[i] >= 0 && x[i] <= 1;
        }
        if (inside)
            starts.push_back(x);
    }
    const int sampleCount =
        std::min(problem.maxEvaluations / 3, 4 + 4 * int(n)) - int(starts.size());
    for (int k = 1; k <= sampleCount; ++k) {
        std::vector<double> x(n);
        for (std::size_t i = 0; i < n; ++i)
            x[i] = halton(k, kPrimes[i % std::size(kPrimes)]);
        starts.push_back(x);
    }
    std::vector<std::pair<std::vector<double>, OptEvaluation>> ranked;
    for (const auto& x : starts) {
        if (search.stopped())
            break;
        ranked.emplace_back(x, search.evaluate(x));
    }
    std::stable_sort(ranked.begin(), ranked.end(),
                     [](const auto& a, const auto& b) { return better(a.second, b.second); });

    // Local searches from the best three distinct starts, sharing what is left of the budget.
    std::vector<std::pair<std::size_t, nlopt::result>> runCodes; // first record, NLopt result
    std::vector<std::vector<double>> used;
    const int runs = 3;
    for (int run = 0; run < runs && !search.stopped(); ++run) {
        const std::vector<double>* x0 = nullptr;
        for (const auto& [x, e] : ranked) {
            bool near = false;
            for (const auto& u : used) {
                double d2 = 0;
                for (std::size_t i = 0; i < n; ++i)
                    d2 += (x[i] - u[i]) * (x[i] - u[i]);
                near = near || d2 < 0.01;
            }
            if (!near) {
                x0 = &x;
                break;
            }
        }
        if (!x0)
            break;
        used.push_back(*x0);
        const int left = problem.maxEvaluations - search.evaluations();
        const int budget =
            run + 1 < runs ? std::max(left / (runs - run), std::min(left, 40)) : left;
        const std::size_t first = search.records().size();
        runCodes.emplace_back(first, search.local(*x0, budget));
    }

    // The answer: the best of every evaluation.
    const auto& rec = search.records();
    const Record* best = nullptr;
    for (const auto& x : rec)
        if (!best || better(x.e, best->e))
            best = &x;
    r.evaluations = search.evaluations();
    r.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    if (!best) {
        r.status = search.cancelled() ? Status::Cancelled : Status::Failed;
        r.reason = search.cancelled() ? "cancelled" : "nothing was evaluated";
        return r;
    }
    // The local run the answer came from (or the first, when a start was best) decides
    // whether the search converged.
    nlopt::result bestCode = nlopt::SUCCESS;
    const auto at = std::size_t(best - rec.data());
    for (const auto& [first, code] : runCodes)
        if (first <= at || &runCodes.front().first == &first)
            bestCode = code;
    r.values = search.values(best->x);
    r.atOptimum = best->e;
    if (search.cancelled()) {
        r.status = Status::Cancelled;
        r.reason = "cancelled after " + std::to_string(r.evaluations) + " evaluations";
    } else if (!best->e.feasible) {
        r.status = Status::Infeasible;
        std::string worst;
        double most = -1;
        for (const auto& cv : best->e.constraints)
            if (!cv.satisfied && cv.violation > most) {
                most = cv.violation;
                worst = cv.text + (cv.note.empty() ? "" : " (" + cv.note + ")");
            }
        r.reason =
            !best->e.evaluated
                ? "no point within the bounds has a stable operating point (" + best->e.reason + ")"
                : "no point within the bounds meets every constraint; the least violated "
                  "misses " +
                      worst;
    } else if (bestCode == nlopt::MAXEVAL_REACHED) {
        r.status = Status::NotConverged;
        r.reason = "the evaluation budget (" + std::to_string(problem.maxEvaluations) +
                   ") ran out before the local search met its tolerance";
    } else if (bestCode < 0 && bestCode != nlopt::ROUNDOFF_LIMITED) {
        r.status = Status::NotConverged;
        r.reason = "the local search failed (NLopt code " + fmt(double(bestCode)) + ")";
    }
    return r;
}

Design applyOptimum(const Design& design, const OptimizeProblem& problem,
                    const OptimizeResult& result) {
    Design d = design;
    for (std::size_t i = 0; i < problem.parameters.size() && i < result.values.size(); ++i)
        setParameter(d, problem.parameters[i].path, result.values[i]);
    return d;
}

} // namespace isolab
