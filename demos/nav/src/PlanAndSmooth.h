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

// One plan of the stack on the current map: 2BIT*, the smoother, the clearance along the result.

#ifndef ARCNAV_NAV_PLAN_AND_SMOOTH_
#define ARCNAV_NAV_PLAN_AND_SMOOTH_

#include <cstddef>
#include <vector>

#include <Eigen/Core>
#include <octomap/OcTree.h>

#include "arcnav/nav/Navigator.h"
#include "arcnav/sim/DiffDriveSimulator.h"
#include "arcnav/world/StateSpaces.h"
#include "Planning.h"

namespace arcnav
{
    namespace nav
    {
        namespace detail
        {
            /** \brief Plan + smooth on the current map: the one call the orchestration makes when it decides to
                (re)plan. */
            struct PlanAndSmooth
            {
                PlanOutcome plan;
                std::vector<Eigen::Vector2d> smoothed;
                bool smoothedOk{false};
                std::size_t reverted{0};
                double curvatureBefore{0.0}, curvatureAfter{0.0};
                double maxCurvatureBefore{0.0}, maxCurvatureAfter{0.0}, turningBefore{0.0}, turningAfter{0.0};
                double smoothMs{0.0};
                double minMapClearance{0.0};
                double minBandClearance{-1.0}; ///< robot edge to the mapped obstacles of its height band (< 0: none)
                std::size_t fieldBytes{0};
            };

            /** \brief Plan from \e from to \e goal in \e world (SE(2), built on \e tree), smooth the path (when the
                smoother is built) and measure the body's clearance along it. */
            PlanAndSmooth planAndSmooth(const World &world, const octomap::OcTree &tree, const RobotModel &model,
                                        const Pose2 &from, const Eigen::Vector2d &goal, double budget,
                                        const Progress &progress, const LogFunction &log);
        } // namespace detail
    }     // namespace nav
} // namespace arcnav

#endif
