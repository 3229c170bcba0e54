// Builds the problems of a configuration: the abstract library's box worlds, plus the runner's own start,
// goal and double enclosures in R^n and a Reeds-Shepp car among the Dubins problem's rectangles.
#ifndef ARCNAV_BENCHMARK_PROBLEM_FACTORY_H
#define ARCNAV_BENCHMARK_PROBLEM_FACTORY_H

#include <string>
#include <vector>

#include <arcnav/problems/AbstractProblems.h>

#include "arcnav/benchmark/Config.h"

namespace arcnav
{
    namespace benchmark
    {
        /** \brief Which enclosures an enclosure problem has. */
        enum class Enclosure
        {
            Start,
            Goal,
            Both
        };

        /** \brief R^n (unit hypercube) with start at 0.25 and goal at 0.75 in every coordinate. An enclosure is a
            hollow hypercube shell (inner half side `halfSize`, walls `wallThickness` thick) centred on the start
            and/or goal with one square opening of side `opening` in the face that looks away from the other end
            (the -x0 face around the start, the +x0 face around the goal), so a path must leave through the back.
            Throws std::invalid_argument for parameters that do not fit in the unit hypercube. */
        problems::Problem makeEnclosureProblem(unsigned int dimension, Enclosure which, double halfSize = 0.1,
                                               double wallThickness = 0.02, double opening = 0.05);

        /** \brief The boxes of one enclosure shell around `centre` with its opening on the face of dimension 0
            on side `side` (-1 or +1). Exposed for the tests. */
        std::vector<problems::AABox> enclosureBoxes(const std::vector<double> &centre, double halfSize,
                                                    double wallThickness, double opening, int side);

        /** \brief A Reeds-Shepp car (forward and reverse) with turning radius `turningRadius` in the world, start and
            goal of problems::makeDubinsBoxWorld(seed, turningRadius). */
        problems::Problem makeReedsSheppBoxWorld(std::uint32_t seed, double turningRadius = 0.08);

        /** \brief Builds the problem a specification describes (named spec.name). Throws ConfigError naming
            spec.where for a problem that cannot be built (e.g. an unreadable map file). */
        problems::Problem makeProblem(const ProblemSpec &spec);
    } // namespace benchmark
} // namespace arcnav

#endif // ARCNAV_BENCHMARK_PROBLEM_FACTORY_H
