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
#include "arcnav/benchmark/Planners.h"

#include <atomic>
#include <functional>
#include <stdexcept>
#include <type_traits>

#include <arcnav/planners/PlannerRegistry.h>

namespace ob = ompl::base;
namespace og = ompl::geometric;

namespace arcnav
{
    namespace benchmark
    {
        namespace
        {
            using Factory = std::function<ob::PlannerPtr(const ob::SpaceInformationPtr &)>;

            std::atomic<solve_clock::Clock::rep> solveStart{0};
            std::atomic<solve_clock::Clock::rep> solveEnd{0};

            // Every planner the runner makes: the registry's planner (planners::Guarded<PlannerT>) whose solve()
            // marks the solve clock. For a peer (every planner but 2BIT*, which is tested for all of its own) only
            // the plain scalar progress properties are kept (best cost, iterations, batches, exact solution): OMPL
            // 1.5.2's BIT* (and ABIT*) progress properties other than the best cost read containers that the planner
            // modifies while the benchmark's thread samples them every millisecond (the runner crashed in
            // BITstar::ImplicitGraph::numSamples()).
            template <class PlannerT, bool Peer>
            class Timed : public planners::Guarded<PlannerT>
            {
            public:
                explicit Timed(const ob::SpaceInformationPtr &si) : planners::Guarded<PlannerT>(si)
                {
                    if (!Peer)
                        return;
                    auto &properties = ob::Planner::plannerProgressProperties_;
                    for (auto it = properties.begin(); it != properties.end();)
                    {
                        const std::string name = it->first.substr(0, it->first.find_last_of(' '));
                        if (name == "best cost" || name == "iterations" || name == "batches" ||
                            name == "exact solution")
                            ++it;
                        else
                            it = properties.erase(it);
                    }
                }

                using PlannerT::solve;
                ob::PlannerStatus solve(const ob::PlannerTerminationCondition &ptc) override
                {
                    solveStart = solve_clock::Clock::now().time_since_epoch().count();
                    const ob::PlannerStatus status = PlannerT::solve(ptc);
                    solveEnd = solve_clock::Clock::now().time_since_epoch().count();
                    return status;
                }
            };

            // The registry's planners as timed ones.
            struct TimedFactories
            {
                std::map<std::string, Factory> factories;

                template <class PlannerT>
                void add(const std::string &name, std::function<void(PlannerT &)> configure)
                {
                    constexpr bool peer = !std::is_same<PlannerT, og::BITstar2>::value;
                    factories[name] = [configure](const ob::SpaceInformationPtr &si)
                    {
                        auto planner = std::make_shared<Timed<PlannerT, peer>>(si);
                        if (configure)
                            configure(*planner);
                        return ob::PlannerPtr(planner);
                    };
                }

                void missing(const std::string &)
                {
                }
            };

            const std::map<std::string, Factory> &timedFactories()
            {
                static const std::map<std::string, Factory> factories = []
                {
                    TimedFactories t;
                    planners::forEachPlanner(t);
                    return t.factories;
                }();
                return factories;
            }
        } // namespace

        namespace solve_clock
        {
            void reset()
            {
                solveStart = 0;
                solveEnd = 0;
            }

            Clock::time_point started()
            {
                return Clock::time_point(Clock::duration(solveStart.load()));
            }

            Clock::time_point ended()
            {
                return Clock::time_point(Clock::duration(solveEnd.load()));
            }
        } // namespace solve_clock

        const std::vector<std::string> &knownPlanners()
        {
            return planners::knownPlanners();
        }

        const std::vector<std::string> &availablePlanners()
        {
            return planners::availablePlanners();
        }

        bool isKnownPlanner(const std::string &name)
        {
            return planners::isKnownPlanner(name);
        }

        bool isAvailablePlanner(const std::string &name)
        {
            return planners::isAvailablePlanner(name);
        }

        ob::PlannerPtr makePlanner(const std::string &name, const ob::SpaceInformationPtr &si,
                                   const std::map<std::string, std::string> &parameters)
        {
            if (!planners::isKnownPlanner(name))
                throw std::invalid_argument("unknown planner '" + name + "'");
            const auto factory = timedFactories().find(name);
            if (factory == timedFactories().end())
                throw std::invalid_argument("planner '" + name + "' is not in the OMPL this runner was built with");
            ob::PlannerPtr planner = factory->second(si);
            // Every planner appears in the log under the name of the config (BIT* and ABIT* with k-nearest graphs as
            // kBITstar/kABITstar, as OMPL names them).
            planner->setName(planners::logName(name));
            planners::setParameters(*planner, name, parameters);
            return planner;
        }
    } // namespace benchmark
} // namespace arcnav
