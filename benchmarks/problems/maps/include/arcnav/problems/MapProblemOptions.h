// How a robot plans in a 3D map (MapProblems.h). Depends on nothing, so that configuration readers can hold it
// without the 3D-world layer.
#ifndef ARCNAV_PROBLEMS_MAP_PROBLEM_OPTIONS_H
#define ARCNAV_PROBLEMS_MAP_PROBLEM_OPTIONS_H

#include <string>
#include <vector>

namespace arcnav
{
    namespace problems
    {
        /** \brief How a robot plans in a map. Strings use the `arcnav plan` command's vocabulary. */
        struct MapProblemOptions
        {
            /** \brief Body description (arcnav::Body::parse): "sphere:0.2", "box:0.4,0.25,0.2", "mesh:FILE", ... */
            std::string robot{"sphere:0.2"};
            /** \brief "r3", "se2" (at `height`) or "se3". */
            std::string space{"r3"};
            /** \brief Height of the body frame for se2 (m). */
            double height{0.0};
            /** \brief "fast" (distance field) or "exact" (FCL). */
            std::string engine{"fast"};
            /** \brief Unknown space: "occupied" or "free". */
            std::string unknown{"occupied"};
            /** \brief Extra distance kept from obstacles (m). */
            double margin{0.0};
            /** \brief Start and goal: x y z (r3), x y yaw (se2) or x y z qx qy qz qw (se3). */
            std::vector<double> start;
            std::vector<double> goal;
        };
    } // namespace problems
} // namespace arcnav

#endif // ARCNAV_PROBLEMS_MAP_PROBLEM_OPTIONS_H
