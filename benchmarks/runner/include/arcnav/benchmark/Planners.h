// The planners the runner can benchmark, by name, and which of them the linked OMPL provides.
#ifndef ARCNAV_BENCHMARK_PLANNERS_H
#define ARCNAV_BENCHMARK_PLANNERS_H

#include <map>
#include <string>
#include <vector>

#include <ompl/base/Planner.h>

namespace arcnav
{
    namespace benchmark
    {
        /** \brief Every planner name the runner knows, available in this build or not. */
        const std::vector<std::string> &knownPlanners();

        /** \brief The names this build can construct (EITstar needs OMPL >= 1.7; BLITstar, AORRTC need 2.0). */
        const std::vector<std::string> &availablePlanners();

        bool isKnownPlanner(const std::string &name);
        bool isAvailablePlanner(const std::string &name);

        /** \brief Allocates the planner `name` (named so in the log), applies `parameters` through
            Planner::params(). Throws std::invalid_argument for an unknown or unavailable name or a parameter the
            planner rejects. */
        ompl::base::PlannerPtr makePlanner(const std::string &name, const ompl::base::SpaceInformationPtr &si,
                                           const std::map<std::string, std::string> &parameters = {});
    } // namespace benchmark
} // namespace arcnav

#endif // ARCNAV_BENCHMARK_PLANNERS_H
