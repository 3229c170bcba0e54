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

// The one planner registry of the project (the CLI, the benchmark runner and the demos): every OMPL geometric
// planner the linked OMPL has, and 2BIT*, by name. Planners that only newer OMPL releases ship are detected from
// their headers, so the same code builds against Debian's OMPL 1.5.2 and against 2.x.
#ifndef ARCNAV_PLANNERS_PLANNER_REGISTRY_
#define ARCNAV_PLANNERS_PLANNER_REGISTRY_

#include <functional>
#include <map>
#include <memory>
#include <string>
#include <vector>

#include <ompl/base/Planner.h>
#include <ompl/geometric/planners/AnytimePathShortening.h>
#include <ompl/geometric/planners/bitstar2/BITstar2.h>
#include <ompl/geometric/planners/cforest/CForest.h>
#include <ompl/geometric/planners/est/BiEST.h>
#include <ompl/geometric/planners/est/EST.h>
#include <ompl/geometric/planners/est/ProjEST.h>
#include <ompl/geometric/planners/fmt/BFMT.h>
#include <ompl/geometric/planners/fmt/FMT.h>
#include <ompl/geometric/planners/informedtrees/ABITstar.h>
#include <ompl/geometric/planners/informedtrees/AITstar.h>
#include <ompl/geometric/planners/informedtrees/BITstar.h>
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
#include <ompl/geometric/planners/rrt/BiTRRT.h>
#include <ompl/geometric/planners/rrt/InformedRRTstar.h>
#include <ompl/geometric/planners/rrt/LBTRRT.h>
#include <ompl/geometric/planners/rrt/LazyLBTRRT.h>
#include <ompl/geometric/planners/rrt/LazyRRT.h>
#include <ompl/geometric/planners/rrt/RRT.h>
#include <ompl/geometric/planners/rrt/RRTConnect.h>
#include <ompl/geometric/planners/rrt/RRTXstatic.h>
#include <ompl/geometric/planners/rrt/RRTsharp.h>
#include <ompl/geometric/planners/rrt/RRTstar.h>
#include <ompl/geometric/planners/rrt/SORRTstar.h>
#include <ompl/geometric/planners/rrt/TRRT.h>
#include <ompl/geometric/planners/sbl/SBL.h>
#include <ompl/geometric/planners/sst/SST.h>
#include <ompl/geometric/planners/stride/STRIDE.h>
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

namespace arcnav
{
    namespace planners
    {
        /** \brief PlannerT, safe to clear() before its first setup(): then only the Planner base is cleared (OMPL
            1.5.2's AIT* crashes in clear() before setup(), and there is nothing of a planner's own to clear then).
            Every planner of the registry is one. */
        template <class PlannerT>
        class Guarded : public PlannerT
        {
        public:
            explicit Guarded(const ompl::base::SpaceInformationPtr &si) : PlannerT(si)
            {
            }

            void setup() override
            {
                PlannerT::setup();
                setUpOnce_ = true;
            }

            void clear() override
            {
                if (setUpOnce_)
                    PlannerT::clear();
                else
                    ompl::base::Planner::clear();
            }

        private:
            bool setUpOnce_{false};
        };

#ifdef ARCNAV_HAVE_AORRTC
        /** \brief OMPL 2.0.2's AORRTC, usable as ompl::tools::Benchmark uses a planner. Its inner AOXRRTConnect is
            made in setup() but cleared in clear() and in the destructor, so before setup() those dereference a null
            pointer: this one has an inner planner from the start (setup() replaces it). Its clear() also marks it
            not set up, and its solve() does not set it up again (the Benchmark sets up once and clears before every
            run): this one sets itself up in solve() when it is not. It neither calls the intermediate-solution
            callback nor stops at its first solution: the progress property "exact solution" shows when that came. */
        class SetUpSafeAORRTC : public ompl::geometric::AORRTC
        {
        public:
            explicit SetUpSafeAORRTC(const ompl::base::SpaceInformationPtr &si);

            using ompl::geometric::AORRTC::solve;
            ompl::base::PlannerStatus solve(const ompl::base::PlannerTerminationCondition &ptc) override;
        };
#endif

        /** \brief Calls `visitor.template add<T>(name, configure)` for every planner of the registry, in the
            registry's order (T the planner's class, configure a std::function<void(T &)> that sets it up as the name
            says, possibly empty), and `visitor.missing(name)` for each planner the linked OMPL lacks. The lists of
            names, makePlanner() and the benchmark runner's timed planners are all made from it. */
        template <class Visitor>
        void forEachPlanner(Visitor &&visitor)
        {
            namespace og = ompl::geometric;
            const auto strategy = [](const std::string &s)
            { return std::function<void(og::BITstar2 &)>([s](og::BITstar2 &p) { p.setConnectionStrategy(s); }); };
            visitor.template add<og::BITstar2>("BITstar2", {});
            visitor.template add<og::BITstar2>("BITstar2-mixed", strategy("mixed"));
            visitor.template add<og::BITstar2>("BITstar2-adaptive", strategy("adaptive"));
            visitor.template add<og::RRTConnect>("RRTConnect", {});
            visitor.template add<og::BITstar>("BITstar", {});
            visitor.template add<og::ABITstar>("ABITstar", {});
            visitor.template add<og::AITstar>("AITstar", {});
            visitor.template add<og::InformedRRTstar>("InformedRRTstar", {});
            visitor.template add<og::RRTstar>("RRTstar", {});
            visitor.template add<og::BFMT>("BFMT", {});
            visitor.template add<og::RRT>("RRT", {});
            visitor.template add<og::SORRTstar>("SORRTstar", {});
            visitor.template add<og::RRTsharp>("RRTsharp", {});
            visitor.template add<og::RRTXstatic>("RRTXstatic", {});
            visitor.template add<og::LazyRRT>("LazyRRT", {});
            visitor.template add<og::LBTRRT>("LBTRRT", {});
            visitor.template add<og::LazyLBTRRT>("LazyLBTRRT", {});
            visitor.template add<og::TRRT>("TRRT", {});
            visitor.template add<og::BiTRRT>("BiTRRT", {});
            visitor.template add<og::EST>("EST", {});
            visitor.template add<og::BiEST>("BiEST", {});
            visitor.template add<og::ProjEST>("ProjEST", {});
            visitor.template add<og::SBL>("SBL", {});
            visitor.template add<og::KPIECE1>("KPIECE1", {});
            visitor.template add<og::BKPIECE1>("BKPIECE1", {});
            visitor.template add<og::LBKPIECE1>("LBKPIECE1", {});
            visitor.template add<og::PRM>("PRM", {});
            visitor.template add<og::PRMstar>("PRMstar", {});
            visitor.template add<og::LazyPRM>("LazyPRM", {});
            visitor.template add<og::LazyPRMstar>("LazyPRMstar", {});
            visitor.template add<og::SPARS>("SPARS", {});
            visitor.template add<og::SPARStwo>("SPARStwo", {});
            visitor.template add<og::STRIDE>("STRIDE", {});
            visitor.template add<og::PDST>("PDST", {});
            visitor.template add<og::FMT>("FMT", {});
            visitor.template add<og::SST>("SST", {});
            visitor.template add<og::AnytimePathShortening>("AnytimePathShortening", {});
            visitor.template add<og::CForest>("CForest", {});
#ifdef ARCNAV_HAVE_EITSTAR
            visitor.template add<og::EITstar>("EITstar", {});
#else
            visitor.missing("EITstar");
#endif
#ifdef ARCNAV_HAVE_BLITSTAR
            visitor.template add<og::BLITstar>("BLITstar", {});
#else
            visitor.missing("BLITstar");
#endif
#ifdef ARCNAV_HAVE_AORRTC
            visitor.template add<SetUpSafeAORRTC>("AORRTC", {});
#else
            visitor.missing("AORRTC");
#endif
        }

        /** \brief Every planner name of the registry, available in this build or not. */
        const std::vector<std::string> &knownPlanners();

        /** \brief The names this build can construct (EITstar needs OMPL >= 1.7; BLITstar, AORRTC need 2.0). */
        const std::vector<std::string> &availablePlanners();

        bool isKnownPlanner(const std::string &name);
        bool isAvailablePlanner(const std::string &name);

        /** \brief The registry's spelling of a planner name given in any case ("rrtconnect" -> "RRTConnect"; "2BIT*"
            and "2BITstar" -> "BITstar2"); empty when the registry has no such planner. */
        std::string canonicalPlannerName(const std::string &name);

        /** \brief The name a planner of the registry carries in logs: its registry name, but "kBITstar" and
            "kABITstar" for BIT* and ABIT* with k-nearest graphs (OMPL renames them so, with a warning, from
            "BITstar"/"ABITstar"; from 1.6 on these are their default names). */
        std::string logName(const std::string &name);

        /** \brief Applies `parameters` through Planner::params(). Throws std::invalid_argument naming the planner
            for a parameter it does not have (listing those it has) or a value it rejects. */
        void setParameters(ompl::base::Planner &planner, const std::string &name,
                           const std::map<std::string, std::string> &parameters);

        /** \brief Allocates the planner `name` (exactly as the registry spells it), named logName(name), with
            `parameters`. Throws std::invalid_argument for an unknown or unavailable name or a rejected parameter. */
        ompl::base::PlannerPtr makePlanner(const std::string &name, const ompl::base::SpaceInformationPtr &si,
                                           const std::map<std::string, std::string> &parameters = {});
    } // namespace planners
} // namespace arcnav

#endif // ARCNAV_PLANNERS_PLANNER_REGISTRY_
