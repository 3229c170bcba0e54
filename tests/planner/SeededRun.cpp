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

// bitstar2_seeded_run --seed N [--evaluations K]
// Seeds OMPL's RNG (possible once per process, hence a program of its own), solves a fixed R^4 box world with 2BIT*
// for K termination-condition evaluations (no clock involved), and prints the status, the final cost and the path
// states at full precision. Exits 0 when the answer is an exact, valid solution. The test SameSeedGivesSameResult
// runs it several times and compares the output.
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <string>

#include <ompl/base/spaces/RealVectorStateSpace.h>
#include <ompl/util/Console.h>
#include <ompl/util/RandomNumbers.h>

#include "TestSupport.h"

namespace ob = ompl::base;

int main(int argc, char **argv)
{
    unsigned long seed = 0ul;
    unsigned long evaluations = 3000ul;
    bool haveSeed = false;
    for (int i = 1; i < argc; ++i)
    {
        if (std::strcmp(argv[i], "--seed") == 0 && i + 1 < argc)
        {
            seed = std::strtoul(argv[++i], nullptr, 10);
            haveSeed = true;
        }
        else if (std::strcmp(argv[i], "--evaluations") == 0 && i + 1 < argc)
            evaluations = std::strtoul(argv[++i], nullptr, 10);
        else
        {
            std::fprintf(stderr, "usage: %s --seed N [--evaluations K]\n", argv[0]);
            return 2;
        }
    }
    if (!haveSeed)
    {
        std::fprintf(stderr, "%s: --seed N is required\n", argv[0]);
        return 2;
    }

    // Before anything creates an RNG.
    ompl::RNG::setSeed(static_cast<std::uint_fast32_t>(seed));
    // Informational messages carry timings; keep stdout to the result.
    ompl::msg::setLogLevel(ompl::msg::LOG_WARN);

    const arcnav::problems::Problem problem = arcnav::problems::makeRandomBoxWorld(4u, 11u);
    auto planner = arcnav::test::makePlanner(problem);
    // The cap only guards against a hang; a run that reaches it is reported and fails.
    bool capped = false;
    const ob::PlannerTerminationCondition cap = arcnav::test::safetyCap(120.0);
    const ob::PlannerStatus status =
        planner->solve(arcnav::test::either(arcnav::test::evaluationLimit(evaluations), ob::PlannerTerminationCondition(
                                                                                            [&cap, &capped]
                                                                                            {
                                                                                                capped =
                                                                                                    capped || cap();
                                                                                                return capped;
                                                                                            })));

    std::printf("status %s\n", status.asString().c_str());
    if (capped)
    {
        std::printf("safety cap reached: the run is not reproducible\n");
        return 1;
    }
    auto path = arcnav::test::solutionPath(problem.pdef());
    if (ob::PlannerStatus::StatusType(status) != ob::PlannerStatus::EXACT_SOLUTION || !path)
        return 1;
    std::printf("cost %.17g\n", arcnav::test::solutionCost(problem.pdef()));
    std::printf("iterations %s\n", arcnav::test::progressValue(*planner, "iterations INTEGER").c_str());
    std::printf("states %zu\n", path->getStateCount());
    for (std::size_t i = 0; i < path->getStateCount(); ++i)
    {
        const double *x = path->getState(i)->as<ob::RealVectorStateSpace::StateType>()->values;
        std::printf("%.17g %.17g %.17g %.17g\n", x[0], x[1], x[2], x[3]);
    }
    std::string why;
    if (!problem.validPath(*path, arcnav::test::fineResolution(problem), &why))
    {
        std::printf("invalid path: %s\n", why.c_str());
        return 1;
    }
    return 0;
}
