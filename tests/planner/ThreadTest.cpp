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

// Progress properties are read from another thread while solve() runs, as ompl::tools::Benchmark does. Run under
// ThreadSanitizer (ctest label tsan) this catches data races between the search and the readers.
#include <atomic>
#include <cmath>
#include <cstdlib>
#include <string>
#include <thread>
#include <vector>

#include "TestSupport.h"

using namespace arcnav;
namespace ob = ompl::base;
using ob::PlannerStatus;

TEST(BITstar2, ProgressPropertiesCanBeReadWhileSolving)
{
    const problems::Problem problem = problems::makeRandomBoxWorld(4u, 2u);
    auto planner = test::makePlanner(problem);
    const ob::Planner::PlannerProgressProperties properties = planner->getPlannerProgressProperties();
    ASSERT_FALSE(properties.empty());

    std::atomic<bool> done{false};
    std::atomic<std::size_t> passes{0u};
    std::vector<std::string> unparsable;
    std::vector<double> iterations;
    std::vector<double> bestCosts;
    std::thread reader(
        [&]
        {
            while (!done.load())
            {
                for (const auto &property : properties)
                {
                    const std::string text = property.second();
                    char *end = nullptr;
                    const double value = std::strtod(text.c_str(), &end);
                    if (end == text.c_str())
                        unparsable.push_back(property.first + " = '" + text + "'");
                    else if (property.first == "iterations INTEGER")
                        iterations.push_back(value);
                    else if (property.first == "best cost DOUBLE")
                        bestCosts.push_back(value);
                }
                ++passes;
            }
        });

    // Solve until there is a solution and the reader has overlapped with the search for a while.
    const ob::ProblemDefinitionPtr pdef = problem.pdef();
    const ob::PlannerTerminationCondition solvedAndRead([&passes, pdef]
                                                        { return pdef->hasExactSolution() && passes.load() >= 200u; });
    const PlannerStatus status = planner->solve(test::either(solvedAndRead, test::safetyCap(60.0)));
    done = true;
    reader.join();

    EXPECT_EQ(PlannerStatus::StatusType(status), PlannerStatus::EXACT_SOLUTION) << status.asString();
    EXPECT_GE(passes.load(), 1u);
    EXPECT_TRUE(unparsable.empty()) << unparsable.front();
    for (std::size_t i = 1; i < iterations.size(); ++i)
        ASSERT_GE(iterations[i], iterations[i - 1]) << "iterations went down between two reads";
    for (std::size_t i = 1; i < bestCosts.size(); ++i)
        ASSERT_LE(bestCosts[i], bestCosts[i - 1]) << "best cost went up between two reads";
    ASSERT_FALSE(bestCosts.empty());
    EXPECT_TRUE(std::isfinite(test::progressDouble(*planner, "best cost DOUBLE")));
}
