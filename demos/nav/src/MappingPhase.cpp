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

#include "MappingPhase.h"

#include <cmath>
#include <string>

#include "Format.h"
#include "MappingDrive.h"

namespace arcnav
{
    namespace nav
    {
        namespace detail
        {
            namespace
            {
                MappingDrive mappingDriveFor(const std::string &name, const Pose2 &start, const Eigen::Vector2d &goal)
                {
                    MappingDrive drive;
                    drive.forward = 2.5;
                    if (name == "lab")
                    {
                        drive.heading = drive.lastTurn = 0.3;
                        return drive;
                    }
                    drive.heading =
                        std::remainder(std::atan2(goal.y() - start.y, goal.x() - start.x) - start.yaw, 2.0 * M_PI);
                    return drive;
                }
            } // namespace

            void runMappingPhase(Robot &robot, const DemoOptions &o, const DemoSetup &setup, DecisionLog &decide,
                                 WorldContact &contact)
            {
                const auto &K = robot.mapCamera.params().intrinsics;
                decide.note("mapping the " + setup.world.name + " world (" + std::to_string(K.width) + "x" +
                            std::to_string(K.height) + " depth frames at the EKF pose)");
                const MappingDrive drive = mappingDriveFor(o.world, setup.start, setup.goal);
                const double ahead = mappingDrive(robot, setup.world, drive, mapFramePeriod(o.shortMode), o.progress);
                if (o.progress)
                    o.progress("mapping", 1.0);
                decide(robot.sim.time(), "mapping drive done (" + std::to_string(robot.mappingFrames) + " frames; " +
                                             fmt(ahead) + " m ahead" +
                                             (ahead < drive.forward - 1e-9
                                                  ? " of " + fmt(drive.forward) + ", as far as the map showed free"
                                                  : "") +
                                             "), planning");
                // The scripted drive is checked like the followed one: the true body against the static world.
                for (const auto &p : robot.sim.groundTruth())
                    if (contact.enters(p.p_world_base.x(), p.p_world_base.y()))
                        decide(p.t, "COLLISION with the static world during the mapping drive");
            }
        } // namespace detail
    }     // namespace nav
} // namespace arcnav
