/* Authors: ARC Nav authors. BSD licence, see the repository's LICENSE. */

#ifndef ARCNAV_CLI_PLANNER_FACTORY_
#define ARCNAV_CLI_PLANNER_FACTORY_

#include <string>
#include <vector>

#include <ompl/base/Planner.h>

namespace arcnav_cli
{
    /** \brief The planner named \e name (case-insensitive; "2BIT*" and "BITstar2" are the same). Throws
        arcnav::Error listing the known names otherwise. */
    ompl::base::PlannerPtr makePlanner(const std::string &name, const ompl::base::SpaceInformationPtr &si);

    /** \brief Throws the arcnav::Error makePlanner() would throw for \e name, without building anything. */
    void validatePlannerName(const std::string &name);

    /** \brief Every name makePlanner() knows. */
    std::vector<std::string> plannerNames();

    /** \brief True when 2BIT* is part of this build. */
    bool haveBITstar2();
} // namespace arcnav_cli

#endif
