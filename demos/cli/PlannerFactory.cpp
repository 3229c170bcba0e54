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

#include <stdexcept>

#include <arcnav/planners/PlannerRegistry.h>

#include "arcnav/common/Error.h"

namespace arcnav_cli
{
    namespace
    {
        std::string knownNames()
        {
            std::string known;
            for (const auto &n : plannerNames())
                known += (known.empty() ? "" : ", ") + n;
            return known;
        }

        // The registry's name for `name` (any case, "2BIT*"), or throws the error the CLI reports.
        std::string resolve(const std::string &name)
        {
            const std::string canonical = arcnav::planners::canonicalPlannerName(name);
            if (canonical.empty())
                throw arcnav::Error("--planner", "name", "expected one of " + knownNames() + ", got '" + name + "'");
            if (!arcnav::planners::isAvailablePlanner(canonical))
                throw arcnav::Error("--planner", "name",
                                    canonical + " is not in the OMPL this build links; pick one of " + knownNames());
            return canonical;
        }
    } // namespace

    bool haveBITstar2()
    {
        return arcnav::planners::isAvailablePlanner("BITstar2");
    }

    std::vector<std::string> plannerNames()
    {
        return arcnav::planners::availablePlanners();
    }

    void validatePlannerName(const std::string &name)
    {
        resolve(name);
    }

    ompl::base::PlannerPtr makePlanner(const std::string &name, const ompl::base::SpaceInformationPtr &si)
    {
        return arcnav::planners::makePlanner(resolve(name), si);
    }
} // namespace arcnav_cli
