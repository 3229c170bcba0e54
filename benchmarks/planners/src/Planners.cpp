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

#include <algorithm>
#include <atomic>
#include <functional>
#include <stdexcept>

#include <ompl/geometric/planners/bitstar2/BITstar2.h>
#include <ompl/geometric/planners/AnytimePathShortening.h>
#include <ompl/geometric/planners/cforest/CForest.h>
#include <ompl/geometric/planners/est/BiEST.h>
#include <ompl/geometric/planners/est/EST.h>
#include <ompl/geometric/planners/est/ProjEST.h>
#include <ompl/geometric/planners/fmt/BFMT.h>
#include <ompl/geometric/planners/fmt/FMT.h>
#include <ompl/geometric/planners/kpiece/BKPIECE1.h>
#include <ompl/geometric/planners/kpiece/KPIECE1.h>
#include <ompl/geometric/planners/kpiece/LBKPIECE1.h>
#include <ompl/geometric/planners/pdst/PDST.h>
#include <ompl/geometric/planners/prm/LazyPRM.h>
#include <ompl/geometric/planners/prm/LazyPRMstar.h>
#include <ompl/geometric/planners/prm/PRM.h>
#include <ompl/geometric/planners/prm/PRMstar.h>
#include <ompl/geometric/planners/prm/SPARS.h>
#include <ompl/geometric/planners/prm/SPARStwo.h>
#include <ompl/geometric/planners/rrt/LBTRRT.h>
#include <ompl/geometric/planners/rrt/LazyLBTRRT.h>
#include <ompl/geometric/planners/rrt/LazyRRT.h>
#include <ompl/geometric/planners/rrt/RRT.h>
#include <ompl/geometric/planners/rrt/RRTXstatic.h>
#include <ompl/geometric/planners/rrt/SORRTstar.h>
#include <ompl/geometric/planners/rrt/TRRT.h>
#include <ompl/geometric/planners/sbl/SBL.h>
#include <ompl/geometric/planners/sst/SST.h>
#include <ompl/geometric/planners/stride/STRIDE.h>
#include <ompl/geometric/planners/informedtrees/ABITstar.h>
#include <ompl/geometric/planners/informedtrees/AITstar.h>
#include <ompl/geometric/planners/informedtrees/BITstar.h>
#include <ompl/geometric/planners/rrt/InformedRRTstar.h>
#include <ompl/geometric/planners/rrt/RRTConnect.h>
#include <ompl/geometric/planners/rrt/RRTstar.h>

// Planners that only newer OMPL releases ship are detected from their headers at compile time, so the same
// runner builds against Debian's 1.5.2 and against 2.x.
#if __has_include(<ompl/geometric/planners/informedtrees/EITstar.h>)
#include <ompl/geometric/planners/informedtrees/EITstar.h>
#define ARCNAV_HAVE_EITSTAR 1
#endif
#if __has_include(<ompl/geometric/planners/lazyinformedtrees/BLITstar.h>)
#include <ompl/geometric/planners/lazyinformedtrees/BLITstar.h>
#define ARCNAV_HAVE_BLITSTAR 1
#endif
#if __has_include(<ompl/geometric/planners/rrt/AORRTC.h>)
#include <ompl/geometric/planners/rrt/AORRTC.h>
#define ARCNAV_HAVE_AORRTC 1
#endif

namespace ob = ompl::base;
namespace og = ompl::geometric;

namespace arcnav
{
    namespace benchmark
    {
        namespace
        {
            using Factory = std::function<ob::PlannerPtr(const ob::SpaceInformationPtr &)>;

            struct Entry
            {
                std::string name;
                Factory make; // empty when this build's OMPL lacks the planner
            };

            std::atomic<solve_clock::Clock::rep> solveStart{0};
            std::atomic<solve_clock::Clock::rep> solveEnd{0};

            // Every planner the runner makes: PlannerT whose solve() marks the solve clock. Peer (every planner but
            // 2BIT*, which is tested for both itself) means:
            // - only the plain scalar progress properties are kept (best cost, iterations, batches, exact solution):
            //   OMPL 1.5.2's BIT* (and ABIT*) progress properties other than the best cost read containers that the
            //   planner modifies while the benchmark's thread samples them every millisecond (the runner crashed in
            //   BITstar::ImplicitGraph::numSamples());
            // - clear() before the first setup() only clears the Planner base: OMPL 1.5.2's AIT* crashes in clear()
            //   before setup(), and there is nothing of the planner's own to clear then.
            template <class PlannerT, bool Peer>
            class Timed : public PlannerT
            {
            public:
                explicit Timed(const ob::SpaceInformationPtr &si) : PlannerT(si)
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

                void setup() override
                {
                    PlannerT::setup();
                    setUpOnce_ = true;
                }

                void clear() override
                {
                    if (Peer && !setUpOnce_)
                        ob::Planner::clear();
                    else
                        PlannerT::clear();
                }

            private:
                bool setUpOnce_{false};
            };

#ifdef ARCNAV_HAVE_AORRTC
            // OMPL 2.0.2's AORRTC makes its inner AOXRRTConnect in setup() but clears it in clear() and in its
            // destructor: cleared or destroyed before setup() (a registry look-up, a failed configuration), it
            // dereferences a null pointer. This one has an inner planner from the start; setup() replaces it.
            // Its clear() also marks it not set up, and its solve() does not set it up again: ompl::tools::Benchmark
            // calls setup() once and clear() before every run, so the second run crashed (AOXRRTConnect::solve() ->
            // PathGeometric::append()). This one sets itself up in solve() when it is not.
            class SetUpSafeAORRTC : public og::AORRTC
            {
            public:
                explicit SetUpSafeAORRTC(const ob::SpaceInformationPtr &si) : og::AORRTC(si)
                {
                    aox_planner = std::make_shared<og::AOXRRTConnect>(si);
                    // AORRTC neither calls the intermediate-solution callback nor stops at its first solution, and
                    // has no progress properties: the benchmark's progress samples of this one (the problem
                    // definition's solutions are guarded by its own lock) show when its first solution appeared.
                    addPlannerProgressProperty("exact solution BOOLEAN",
                                               [this]
                                               {
                                                   const ob::ProblemDefinitionPtr pdef = pdef_;
                                                   return pdef && pdef->hasExactSolution() ? "1" : "0";
                                               });
                }

                using og::AORRTC::solve;
                ob::PlannerStatus solve(const ob::PlannerTerminationCondition &ptc) override
                {
                    if (!isSetup())
                        setup();
                    return og::AORRTC::solve(ptc);
                }
            };
#endif

            template <class PlannerT>
            Factory ompl()
            {
                return [](const ob::SpaceInformationPtr &si) { return std::make_shared<Timed<PlannerT, true>>(si); };
            }

            ob::PlannerPtr bitstar2(const ob::SpaceInformationPtr &si, const std::string &strategy)
            {
                auto planner = std::make_shared<Timed<og::BITstar2, false>>(si);
                planner->setConnectionStrategy(strategy);
                return planner;
            }

            const std::vector<Entry> &registry()
            {
                static const std::vector<Entry> entries{
                    {"BITstar2-mixed", [](const ob::SpaceInformationPtr &si) { return bitstar2(si, "mixed"); }},
                    {"BITstar2-adaptive", [](const ob::SpaceInformationPtr &si) { return bitstar2(si, "adaptive"); }},
                    {"RRTConnect", ompl<og::RRTConnect>()},
                    {"BITstar", ompl<og::BITstar>()},
                    {"ABITstar", ompl<og::ABITstar>()},
                    {"AITstar", ompl<og::AITstar>()},
                    {"InformedRRTstar", ompl<og::InformedRRTstar>()},
                    {"RRTstar", ompl<og::RRTstar>()},
                    {"BFMT", ompl<og::BFMT>()},
                    // The other geometric planners of OMPL.app's ompl_benchmark, so that its .cfg files run unchanged.
                    {"RRT", ompl<og::RRT>()},
                    {"SORRTstar", ompl<og::SORRTstar>()},
                    {"LazyRRT", ompl<og::LazyRRT>()},
                    {"LBTRRT", ompl<og::LBTRRT>()},
                    {"LazyLBTRRT", ompl<og::LazyLBTRRT>()},
                    {"RRTXstatic", ompl<og::RRTXstatic>()},
                    {"TRRT", ompl<og::TRRT>()},
                    {"EST", ompl<og::EST>()},
                    {"BiEST", ompl<og::BiEST>()},
                    {"ProjEST", ompl<og::ProjEST>()},
                    {"SBL", ompl<og::SBL>()},
                    {"KPIECE1", ompl<og::KPIECE1>()},
                    {"BKPIECE1", ompl<og::BKPIECE1>()},
                    {"LBKPIECE1", ompl<og::LBKPIECE1>()},
                    {"PRM", ompl<og::PRM>()},
                    {"PRMstar", ompl<og::PRMstar>()},
                    {"LazyPRM", ompl<og::LazyPRM>()},
                    {"LazyPRMstar", ompl<og::LazyPRMstar>()},
                    {"SPARS", ompl<og::SPARS>()},
                    {"SPARStwo", ompl<og::SPARStwo>()},
                    {"STRIDE", ompl<og::STRIDE>()},
                    {"PDST", ompl<og::PDST>()},
                    {"FMT", ompl<og::FMT>()},
                    {"SST", ompl<og::SST>()},
                    {"AnytimePathShortening", ompl<og::AnytimePathShortening>()},
                    {"CForest", ompl<og::CForest>()},
#ifdef ARCNAV_HAVE_EITSTAR
                    {"EITstar", ompl<og::EITstar>()},
#else
                    {"EITstar", {}},
#endif
#ifdef ARCNAV_HAVE_BLITSTAR
                    {"BLITstar", ompl<og::BLITstar>()},
#else
                    {"BLITstar", {}},
#endif
#ifdef ARCNAV_HAVE_AORRTC
                    {"AORRTC", ompl<SetUpSafeAORRTC>()},
#else
                    {"AORRTC", {}},
#endif
                };
                return entries;
            }

            const Entry *find(const std::string &name)
            {
                for (const auto &e : registry())
                    if (e.name == name)
                        return &e;
                return nullptr;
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
            static const std::vector<std::string> names = []
            {
                std::vector<std::string> n;
                for (const auto &e : registry())
                    n.push_back(e.name);
                return n;
            }();
            return names;
        }

        const std::vector<std::string> &availablePlanners()
        {
            static const std::vector<std::string> names = []
            {
                std::vector<std::string> n;
                for (const auto &e : registry())
                    if (e.make)
                        n.push_back(e.name);
                return n;
            }();
            return names;
        }

        bool isKnownPlanner(const std::string &name)
        {
            return find(name) != nullptr;
        }

        bool isAvailablePlanner(const std::string &name)
        {
            const Entry *e = find(name);
            return e != nullptr && static_cast<bool>(e->make);
        }

        ob::PlannerPtr makePlanner(const std::string &name, const ob::SpaceInformationPtr &si,
                                   const std::map<std::string, std::string> &parameters)
        {
            const Entry *e = find(name);
            if (e == nullptr)
                throw std::invalid_argument("unknown planner '" + name + "'");
            if (!e->make)
                throw std::invalid_argument("planner '" + name + "' is not in the OMPL this runner was built with");
            ob::PlannerPtr planner = e->make(si);
            // The k-nearest variants of BIT* and ABIT* may not be called "BITstar"/"ABITstar" (OMPL renames them, with
            // a warning, to "kBITstar"/"kABITstar", their default names from 1.6 on); every other planner appears in
            // the log under the name of the config.
            planner->setName(name == "BITstar" || name == "ABITstar" ? "k" + name : name);
            for (const auto &kv : parameters)
            {
                if (!planner->params().hasParam(kv.first))
                {
                    std::vector<std::string> names;
                    planner->params().getParamNames(names);
                    std::string list;
                    for (const auto &n : names)
                        list += (list.empty() ? "" : ", ") + n;
                    throw std::invalid_argument("planner '" + name + "' has no parameter '" + kv.first +
                                                "'; expected one of: " + list);
                }
                if (!planner->params().setParam(kv.first, kv.second))
                    throw std::invalid_argument("planner '" + name + "' rejected " + kv.first + " = '" + kv.second +
                                                "'");
            }
            return planner;
        }
    } // namespace benchmark
} // namespace arcnav
