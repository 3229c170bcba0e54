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

// How a robot plans in a 3D map (MapProblems.h). Depends on nothing, so that configuration readers can hold it
// without the 3D-world layer.
#ifndef ARCNAV_PROBLEMS_MAP_PROBLEM_OPTIONS_
#define ARCNAV_PROBLEMS_MAP_PROBLEM_OPTIONS_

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

#endif // ARCNAV_PROBLEMS_MAP_PROBLEM_OPTIONS_
