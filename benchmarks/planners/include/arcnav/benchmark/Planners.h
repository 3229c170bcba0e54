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

// The planners the runner can benchmark, by name, and which of them the linked OMPL provides.
#ifndef ARCNAV_BENCHMARK_PLANNERS_
#define ARCNAV_BENCHMARK_PLANNERS_

#include <chrono>
#include <map>
#include <string>
#include <vector>

#include <ompl/base/Planner.h>

namespace arcnav
{
    namespace benchmark
    {
        /** \brief When the latest solve() of a planner made by makePlanner() started and ended (steady clock).
            Every planner the runner makes is wrapped so that its solve() marks these: the time to first solution is
            then measured from the same instant for every planner, the start of its solve(). (The Benchmark calls
            solve() in a thread it starts for the run: timing from the pre-run event would charge the thread start to
            planners that report intermediate solutions only, since the others are timed by the Benchmark's own clock,
            which starts in that thread.) One benchmark at a time per process. */
        namespace solve_clock
        {
            using Clock = std::chrono::steady_clock;
            /** \brief Forget the last solve (the pre-run event). */
            void reset();
            /** \brief Start of the latest solve(); Clock::time_point{} if none since reset(). */
            Clock::time_point started();
            /** \brief End of the latest solve(); Clock::time_point{} if it has not returned since reset(). */
            Clock::time_point ended();
        } // namespace solve_clock

        /** \brief Every planner name the runner knows, available in this build or not: the project's registry
            (arcnav/planners/PlannerRegistry.h). */
        const std::vector<std::string> &knownPlanners();

        /** \brief The names this build can construct (EITstar needs OMPL >= 1.7; BLITstar, AORRTC need 2.0). */
        const std::vector<std::string> &availablePlanners();

        bool isKnownPlanner(const std::string &name);
        bool isAvailablePlanner(const std::string &name);

        /** \brief Allocates the registry's planner `name`, timed (see solve_clock; named so in the log), applies
            `parameters` through
            Planner::params(). Throws std::invalid_argument for an unknown or unavailable name or a parameter the
            planner rejects. */
        ompl::base::PlannerPtr makePlanner(const std::string &name, const ompl::base::SpaceInformationPtr &si,
                                           const std::map<std::string, std::string> &parameters = {});
    } // namespace benchmark
} // namespace arcnav

#endif // ARCNAV_BENCHMARK_PLANNERS_
