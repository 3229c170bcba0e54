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

// The demo's output files.

#ifndef ARCNAV_NAV_DEMO_OUTPUTS_
#define ARCNAV_NAV_DEMO_OUTPUTS_

#include <string>
#include <vector>

#include <Eigen/Core>

#include "arcnav/nav/Navigator.h"
#include "arcnav/sim/DiffDriveSimulator.h"
#include "DemoStatistics.h"
#include "Robot.h"

namespace arcnav
{
    namespace nav
    {
        namespace detail
        {
            /** \brief What the demo drew and logged besides the robot's own records. */
            struct DemoRecord
            {
                std::vector<Eigen::Vector2d> planned, smoothed;      ///< the first plan, before and after smoothing
                std::vector<std::vector<Eigen::Vector2d>> replanned; ///< every later leg
                Pose2 start;
                Eigen::Vector2d goal{0.0, 0.0};
                std::vector<std::string> monitorLog;          ///< the blockage monitor's log
                std::vector<std::string> collisionMonitorLog; ///< the collision monitor's: each change of decision
            };

            /** \brief The map as mapped, before planning (so that a failed plan leaves something to look at):
                map_after_mapping.bt and slice_after_mapping.png in \e outDir. */
            void writeMappingSnapshot(const Robot &robot, const std::string &world, const std::string &outDir);

            /** \brief The demo's outputs in \e outDir (map, slice, trajectories, top view, error plot, decisions
                log), each listed in summary.files. */
            void writeDemoOutputs(const Robot &robot, const DemoRecord &record, const Accuracy &accuracy,
                                  const std::string &outDir, DemoSummary &summary);
        } // namespace detail
    }     // namespace nav
} // namespace arcnav

#endif
