// system/sphSolution sub-dictionaries p, U, T (CASES.md settings table).
#include <climits>

#include "io/Dictionary.hpp"
#include "linearSolvers/LinearSolver.hpp"
#include "linearSolvers/LinearSolverDetail.hpp"

namespace spherule {

LinearSolverSettings readLinearSolverSettings(const Dictionary& dict)
{
    dict.checkKeywords({"solver", "preconditioner", "tolerance", "maxIter", "reusePreconditioner"});
    LinearSolverSettings settings;
    settings.solver = dict.getChoiceOr("solver", detail::linearSolverNames(), settings.solver);

    if (detail::isDirectSolver(settings.solver)) {
        settings.preconditioner = "none";
        if (dict.found("preconditioner") && dict.getWord("preconditioner") != "none")
            throw dict.error("preconditioner", settings.solver +
                                                   " is a direct solver and takes no preconditioner "
                                                   "(remove the entry or write none)");
    } else {
        settings.preconditioner = dict.getChoiceOr("preconditioner", detail::preconditionerNames(),
                                                   detail::defaultPreconditioner(settings.solver));
        if (const std::string why = detail::incompatibility(settings.solver, settings.preconditioner);
            !why.empty())
            throw dict.error(dict.found("preconditioner") ? "preconditioner" : "solver", why);
    }

    settings.tolerance = dict.getScalarOr("tolerance", settings.tolerance);
    if (!(settings.tolerance > 0))
        throw dict.error("tolerance", "must be positive (a relative residual |b - Ax|/|b|)");

    const long long maxIter = dict.getIntOr("maxIter", settings.maxIter);
    if (maxIter < 1) throw dict.error("maxIter", "must be at least 1");
    if (maxIter > INT_MAX) throw dict.error("maxIter", "must be at most " + std::to_string(INT_MAX));
    settings.maxIter = static_cast<int>(maxIter);

    const long long reuse = dict.getIntOr("reusePreconditioner", settings.reusePreconditioner);
    if (reuse < 0) throw dict.error("reusePreconditioner", "must be at least 0 (0: rebuild at every step)");
    if (reuse > INT_MAX) throw dict.error("reusePreconditioner", "must be at most " + std::to_string(INT_MAX));
    if (reuse > 0 && detail::isDirectSolver(settings.solver))
        throw dict.error("reusePreconditioner", settings.solver +
                                                    " is a direct solver: it factorises every new matrix "
                                                    "(remove the entry)");
    settings.reusePreconditioner = static_cast<int>(reuse);
    return settings;
}

}  // namespace spherule
