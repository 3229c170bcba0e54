/*********************************************************************
 * Software License Agreement (BSD License)
 *
 *  Copyright (c) 2026, ARC Nav authors
 *  All rights reserved.
 *
 *  Redistribution and use in source and binary forms, with or without
 *  modification, are permitted provided that the following conditions
 *  are met:
 *
 *   * Redistributions of source code must retain the above copyright
 *     notice, this list of conditions and the following disclaimer.
 *   * Redistributions in binary form must reproduce the above
 *     copyright notice, this list of conditions and the following
 *     disclaimer in the documentation and/or other materials provided
 *     with the distribution.
 *   * Neither the name of the copyright holder nor the names of its
 *     contributors may be used to endorse or promote products derived
 *     from this software without specific prior written permission.
 *
 *  THIS SOFTWARE IS PROVIDED BY THE COPYRIGHT HOLDERS AND CONTRIBUTORS
 *  "AS IS" AND ANY EXPRESS OR IMPLIED WARRANTIES, INCLUDING, BUT NOT
 *  LIMITED TO, THE IMPLIED WARRANTIES OF MERCHANTABILITY AND FITNESS
 *  FOR A PARTICULAR PURPOSE ARE DISCLAIMED. IN NO EVENT SHALL THE
 *  COPYRIGHT OWNER OR CONTRIBUTORS BE LIABLE FOR ANY DIRECT, INDIRECT,
 *  INCIDENTAL, SPECIAL, EXEMPLARY, OR CONSEQUENTIAL DAMAGES (INCLUDING,
 *  BUT NOT LIMITED TO, PROCUREMENT OF SUBSTITUTE GOODS OR SERVICES;
 *  LOSS OF USE, DATA, OR PROFITS; OR BUSINESS INTERRUPTION) HOWEVER
 *  CAUSED AND ON ANY THEORY OF LIABILITY, WHETHER IN CONTRACT, STRICT
 *  LIABILITY, OR TORT (INCLUDING NEGLIGENCE OR OTHERWISE) ARISING IN
 *  ANY WAY OUT OF THE USE OF THIS SOFTWARE, EVEN IF ADVISED OF THE
 *  POSSIBILITY OF SUCH DAMAGE.
 *********************************************************************/

/* Authors: ARC Nav authors */

// Builds the problems of a configuration: the abstract library's box worlds, plus the runner's own start,
// goal and double enclosures in R^n and a Reeds-Shepp car among the Dubins problem's rectangles.
#ifndef ARCNAV_BENCHMARK_PROBLEM_FACTORY_
#define ARCNAV_BENCHMARK_PROBLEM_FACTORY_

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

        /** \brief Builds the problem a specification describes (named spec.name). Throws arcnav::Error naming
            spec.where for a problem that cannot be built (e.g. an unreadable map file). */
        problems::Problem makeProblem(const ProblemSpec &spec);
    } // namespace benchmark
} // namespace arcnav

#endif // ARCNAV_BENCHMARK_PROBLEM_FACTORY_
