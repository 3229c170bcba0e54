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

#include "arcnav/planners/PlannerRegistry.h"

#include <algorithm>
#include <cctype>
#include <stdexcept>

namespace ob = ompl::base;
namespace og = ompl::geometric;

namespace arcnav
{
    namespace planners
    {
#ifdef ARCNAV_HAVE_AORRTC
        SetUpSafeAORRTC::SetUpSafeAORRTC(const ob::SpaceInformationPtr &si) : og::AORRTC(si)
        {
            aox_planner = std::make_shared<og::AOXRRTConnect>(si);
            // The benchmark's progress samples of this property (the problem definition's solutions are guarded by
            // its own lock) show when the first solution appeared.
            addPlannerProgressProperty("exact solution BOOLEAN",
                                       [this]
                                       {
                                           const ob::ProblemDefinitionPtr pdef = pdef_;
                                           return pdef && pdef->hasExactSolution() ? "1" : "0";
                                       });
        }

        ob::PlannerStatus SetUpSafeAORRTC::solve(const ob::PlannerTerminationCondition &ptc)
        {
            if (!isSetup())
                setup();
            return og::AORRTC::solve(ptc);
        }
#endif

        namespace
        {
            using Factory = std::function<ob::PlannerPtr(const ob::SpaceInformationPtr &)>;

            struct Entry
            {
                std::string name;
                Factory make; // empty when this build's OMPL lacks the planner
            };

            struct Collect
            {
                std::vector<Entry> entries;

                template <class PlannerT>
                void add(const std::string &name, std::function<void(PlannerT &)> configure)
                {
                    entries.push_back({name, [configure](const ob::SpaceInformationPtr &si)
                                       {
                                           auto planner = std::make_shared<Guarded<PlannerT>>(si);
                                           if (configure)
                                               configure(*planner);
                                           return ob::PlannerPtr(planner);
                                       }});
                }

                void missing(const std::string &name)
                {
                    entries.push_back({name, {}});
                }
            };

            const std::vector<Entry> &registry()
            {
                static const std::vector<Entry> entries = []
                {
                    Collect c;
                    forEachPlanner(c);
                    return c.entries;
                }();
                return entries;
            }

            const Entry *find(const std::string &name)
            {
                for (const auto &e : registry())
                    if (e.name == name)
                        return &e;
                return nullptr;
            }

            std::string lower(std::string s)
            {
                std::transform(s.begin(), s.end(), s.begin(), [](unsigned char c) { return std::tolower(c); });
                return s;
            }
        } // namespace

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

        std::string canonicalPlannerName(const std::string &name)
        {
            const std::string key = lower(name);
            if (key == "2bit*" || key == "2bitstar")
                return "BITstar2";
            for (const auto &e : registry())
                if (lower(e.name) == key)
                    return e.name;
            return "";
        }

        std::string logName(const std::string &name)
        {
            return name == "BITstar" || name == "ABITstar" ? "k" + name : name;
        }

        void setParameters(ob::Planner &planner, const std::string &name,
                           const std::map<std::string, std::string> &parameters)
        {
            for (const auto &kv : parameters)
            {
                if (!planner.params().hasParam(kv.first))
                {
                    std::vector<std::string> names;
                    planner.params().getParamNames(names);
                    std::string list;
                    for (const auto &n : names)
                        list += (list.empty() ? "" : ", ") + n;
                    throw std::invalid_argument("planner '" + name + "' has no parameter '" + kv.first +
                                                "'; expected one of: " + list);
                }
                if (!planner.params().setParam(kv.first, kv.second))
                    throw std::invalid_argument("planner '" + name + "' rejected " + kv.first + " = '" + kv.second +
                                                "'");
            }
        }

        ob::PlannerPtr makePlanner(const std::string &name, const ob::SpaceInformationPtr &si,
                                   const std::map<std::string, std::string> &parameters)
        {
            const Entry *e = find(name);
            if (e == nullptr)
                throw std::invalid_argument("unknown planner '" + name + "'");
            if (!e->make)
                throw std::invalid_argument("planner '" + name + "' is not in the OMPL this build links");
            ob::PlannerPtr planner = e->make(si);
            planner->setName(logName(name));
            setParameters(*planner, name, parameters);
            return planner;
        }
    } // namespace planners
} // namespace arcnav
