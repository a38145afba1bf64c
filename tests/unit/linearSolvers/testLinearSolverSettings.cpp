// system/sphSolution sub-dictionaries -> LinearSolverSettings (CASES.md settings table).
#include <gtest/gtest.h>

#include <string>

#include "core/Error.hpp"
#include "io/Dictionary.hpp"
#include "linearSolvers/LinearSolver.hpp"

namespace spherule {
namespace {

LinearSolverSettings read(const std::string& text, const std::string& system = "p")
{
    const Dictionary dict = Dictionary::parse(text, "system/sphSolution");
    return readLinearSolverSettings(dict.subDict(system));
}

// The full message of the error that reading `text` throws.
std::string errorOf(const std::string& text)
{
    try {
        read(text);
    } catch (const Error& error) {
        return error.what();
    }
    return "no error";
}

TEST(LinearSolverSettings, DefaultsOfCasesMd)
{
    const LinearSolverSettings settings = read("p { }\n");
    EXPECT_EQ(settings.solver, "CG");
    EXPECT_EQ(settings.preconditioner, "incompleteCholesky");
    EXPECT_EQ(settings.tolerance, 1e-8);
    EXPECT_EQ(settings.maxIter, 1000);
}

TEST(LinearSolverSettings, EveryEntry)
{
    const LinearSolverSettings settings = read(
        "p { solver CG; preconditioner jacobi; tolerance 1e-10; maxIter 250; }\n"
        "U { solver UMFPACK; }\n",
        "p");
    EXPECT_EQ(settings.solver, "CG");
    EXPECT_EQ(settings.preconditioner, "jacobi");
    EXPECT_EQ(settings.tolerance, 1e-10);
    EXPECT_EQ(settings.maxIter, 250);
    EXPECT_EQ(read("p { }\nU { solver UMFPACK; }\n", "U").solver, "UMFPACK");
}

TEST(LinearSolverSettings, ReusePreconditioner)
{
    EXPECT_EQ(read("p { }").reusePreconditioner, 0);
    EXPECT_EQ(read("p { preconditioner amg; reusePreconditioner 10; }").reusePreconditioner, 10);
    const std::string negative = errorOf("p\n{\n    reusePreconditioner -1;\n}\n");
    EXPECT_EQ(negative.rfind("system/sphSolution:3:", 0), 0u) << negative;
    EXPECT_NE(negative.find("p.reusePreconditioner: must be at least 0"), std::string::npos) << negative;
    EXPECT_EQ(read("p { solver CHOLMOD; reusePreconditioner 20; }").reusePreconditioner, 20);  // kept factor
    const std::string direct = errorOf("p\n{\n    solver UMFPACK;\n    reusePreconditioner 3;\n}\n");
    EXPECT_EQ(direct.rfind("system/sphSolution:4:", 0), 0u) << direct;
    EXPECT_NE(direct.find("UMFPACK factorises every new matrix"), std::string::npos) << direct;
}

TEST(LinearSolverSettings, PreconditionerDefaultsToTheSolversOwn)
{
    EXPECT_EQ(read("p { solver BiCGSTAB; }").preconditioner, "ILUT");
    EXPECT_EQ(read("p { solver CHOLMOD; }").preconditioner, "none");
    EXPECT_EQ(read("p { solver UMFPACK; preconditioner none; }").preconditioner, "none");
}

TEST(LinearSolverSettings, SettingsCreateTheirSolver)
{
    const LinearSolverSettings settings = read("p { solver BiCGSTAB; preconditioner jacobi; }");
    EXPECT_EQ(LinearSolver::create("p", settings)->method(), "BiCGSTAB+jacobi");
}

TEST(LinearSolverSettings, UnknownKeywordWithSuggestion)
{
    EXPECT_EQ(errorOf("p\n{\n    solver CG;\n    tolerence 1e-6;\n}\n"),
              "system/sphSolution:4:5: p.tolerence: unknown keyword (did you mean tolerance?)");
}

TEST(LinearSolverSettings, UnknownNamesAreLocated)
{
    const std::string solver = errorOf("p\n{\n    solver GMRES;\n}\n");
    EXPECT_EQ(solver.rfind("system/sphSolution:3:", 0), 0u) << solver;
    EXPECT_NE(solver.find("p.solver: invalid choice 'GMRES'"), std::string::npos) << solver;
    EXPECT_NE(solver.find("CG BiCGSTAB CHOLMOD UMFPACK"), std::string::npos) << solver;

    const std::string preconditioner = errorOf("p\n{\n    preconditioner IC;\n}\n");
    EXPECT_EQ(preconditioner.rfind("system/sphSolution:3:", 0), 0u) << preconditioner;
    EXPECT_NE(preconditioner.find("p.preconditioner: invalid choice 'IC'"), std::string::npos) << preconditioner;
}

TEST(LinearSolverSettings, IncompatiblePairsAreLocated)
{
    const std::string cg = errorOf("p\n{\n    solver CG;\n    preconditioner ILUT;\n}\n");
    EXPECT_EQ(cg.rfind("system/sphSolution:4:", 0), 0u) << cg;
    EXPECT_NE(cg.find("p.preconditioner: CG needs a symmetric preconditioner and ILUT is not"),
              std::string::npos) << cg;

    const std::string bicgstab = errorOf("p\n{\n    solver BiCGSTAB;\n    preconditioner incompleteCholesky;\n}\n");
    EXPECT_EQ(bicgstab.rfind("system/sphSolution:4:", 0), 0u) << bicgstab;
    EXPECT_NE(bicgstab.find("use ILUT or jacobi"), std::string::npos) << bicgstab;

    const std::string direct = errorOf("p\n{\n    solver CHOLMOD;\n    preconditioner jacobi;\n}\n");
    EXPECT_EQ(direct.rfind("system/sphSolution:4:", 0), 0u) << direct;
    EXPECT_NE(direct.find("CHOLMOD is a direct solver and takes no preconditioner"), std::string::npos) << direct;
}

TEST(LinearSolverSettings, ToleranceAndMaxIterRanges)
{
    const std::string zero = errorOf("p\n{\n    tolerance 0;\n}\n");
    EXPECT_EQ(zero.rfind("system/sphSolution:3:", 0), 0u) << zero;
    EXPECT_NE(zero.find("p.tolerance: must lie strictly between 0 and 1"), std::string::npos) << zero;
    EXPECT_NE(errorOf("p { tolerance -1e-8; }").find("p.tolerance: must lie strictly between 0 and 1"), std::string::npos);
    // A relative residual of 1 or above is met by the starting guess: every solve would do nothing.
    EXPECT_NE(errorOf("p { tolerance 1; }").find("p.tolerance: must lie strictly between 0 and 1"), std::string::npos);
    EXPECT_NE(errorOf("p { tolerance 2; }").find("p.tolerance: must lie strictly between 0 and 1"), std::string::npos);

    const std::string maxIter = errorOf("p\n{\n    maxIter 0;\n}\n");
    EXPECT_EQ(maxIter.rfind("system/sphSolution:3:", 0), 0u) << maxIter;
    EXPECT_NE(maxIter.find("p.maxIter: must be at least 1"), std::string::npos) << maxIter;
    EXPECT_NE(errorOf("p { maxIter 1e3; }").find("p.maxIter"), std::string::npos);
    EXPECT_NE(errorOf("p { maxIter 99999999999; }").find("p.maxIter: must be at most"), std::string::npos);
}

}  // namespace
}  // namespace spherule
