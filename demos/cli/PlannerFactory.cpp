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

#include "PlannerFactory.h"

#include <algorithm>
#include <functional>
#include <map>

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
#ifdef ARCNAV_HAVE_BITSTAR2
#include "ompl/geometric/planners/bitstar2/BITstar2.h"
#endif

#include "arcnav/Error.h"

namespace arcnav_cli
{
    namespace og = ompl::geometric;
    namespace
    {
        using Factory = std::function<ompl::base::PlannerPtr(const ompl::base::SpaceInformationPtr &)>;

        template <typename P>
        Factory make()
        {
            return [](const ompl::base::SpaceInformationPtr &si) { return std::make_shared<P>(si); };
        }

        const std::map<std::string, std::pair<std::string, Factory>> &table()
        {
            // lower-case key -> (display name, factory)
            static const std::map<std::string, std::pair<std::string, Factory>> t = []
            {
                std::map<std::string, std::pair<std::string, Factory>> m;
                auto add = [&m](const std::string &name, Factory f)
                {
                    std::string key = name;
                    std::transform(key.begin(), key.end(), key.begin(), ::tolower);
                    m[key] = {name, std::move(f)};
                };
#ifdef ARCNAV_HAVE_BITSTAR2
                add("BITstar2", make<og::BITstar2>());
#endif
                add("RRT", make<og::RRT>());
                add("RRTConnect", make<og::RRTConnect>());
                add("RRTstar", make<og::RRTstar>());
                add("RRTsharp", make<og::RRTsharp>());
                add("RRTXstatic", make<og::RRTXstatic>());
                add("InformedRRTstar", make<og::InformedRRTstar>());
                add("SORRTstar", make<og::SORRTstar>());
                add("LazyRRT", make<og::LazyRRT>());
                add("TRRT", make<og::TRRT>());
                add("BiTRRT", make<og::BiTRRT>());
                add("LBTRRT", make<og::LBTRRT>());
                add("LazyLBTRRT", make<og::LazyLBTRRT>());
                add("BITstar", make<og::BITstar>());
                add("ABITstar", make<og::ABITstar>());
                add("AITstar", make<og::AITstar>());
                add("PRM", make<og::PRM>());
                add("PRMstar", make<og::PRMstar>());
                add("LazyPRM", make<og::LazyPRM>());
                add("LazyPRMstar", make<og::LazyPRMstar>());
                add("SPARS", make<og::SPARS>());
                add("SPARStwo", make<og::SPARStwo>());
                add("FMT", make<og::FMT>());
                add("BFMT", make<og::BFMT>());
                add("KPIECE1", make<og::KPIECE1>());
                add("BKPIECE1", make<og::BKPIECE1>());
                add("LBKPIECE1", make<og::LBKPIECE1>());
                add("EST", make<og::EST>());
                add("BiEST", make<og::BiEST>());
                add("ProjEST", make<og::ProjEST>());
                add("SBL", make<og::SBL>());
                add("STRIDE", make<og::STRIDE>());
                add("PDST", make<og::PDST>());
                add("SST", make<og::SST>());
                return m;
            }();
            return t;
        }
    } // namespace

    ompl::base::PlannerPtr makePlanner(const std::string &name, const ompl::base::SpaceInformationPtr &si, bool build);

    bool haveBITstar2()
    {
#ifdef ARCNAV_HAVE_BITSTAR2
        return true;
#else
        return false;
#endif
    }

    std::vector<std::string> plannerNames()
    {
        std::vector<std::string> names;
        for (const auto &entry : table())
            names.push_back(entry.second.first);
        return names;
    }

    void validatePlannerName(const std::string &name)
    {
        makePlanner(name, nullptr, false);
    }

    ompl::base::PlannerPtr makePlanner(const std::string &name, const ompl::base::SpaceInformationPtr &si)
    {
        return makePlanner(name, si, true);
    }

    ompl::base::PlannerPtr makePlanner(const std::string &name, const ompl::base::SpaceInformationPtr &si, bool build)
    {
        std::string key = name;
        std::transform(key.begin(), key.end(), key.begin(), ::tolower);
        if (key == "2bit*" || key == "2bitstar")
            key = "bitstar2";
        const auto it = table().find(key);
        if (it == table().end())
        {
            std::string known;
            for (const auto &n : plannerNames())
                known += (known.empty() ? "" : ", ") + n;
            if (key == "bitstar2")
                throw arcnav::Error("--planner", "name",
                                    "2BIT* (BITstar2) is not part of this build; pick one of " + known);
            throw arcnav::Error("--planner", "name", "expected one of " + known + ", got '" + name + "'");
        }
        return build ? it->second.second(si) : nullptr;
    }
} // namespace arcnav_cli
