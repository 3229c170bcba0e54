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

// The drive as a PNG sequence: the map's slice filling in, the driven path, the robot and its current path.

#ifndef ARCNAV_NAV_DRIVE_FRAMES_
#define ARCNAV_NAV_DRIVE_FRAMES_

#include <string>
#include <vector>

#include <Eigen/Core>

#include "arcnav/nav/Navigator.h"
#include "arcnav/sim/World.h"

namespace arcnav
{
    namespace nav
    {
        namespace detail
        {
            struct Robot;

            /** \brief Every \e period seconds of simulated time, a picture of the map as it stands (the slice at the
                camera's height, on a canvas that covers the world), the path driven so far, the robot and the path
                it follows, with its caption, as DIR/frame_NNNN.png. */
            class DriveFrames
            {
            public:
                DriveFrames(std::string dir, const sim::World &world, std::string worldName, double period);

                /** \brief A frame when one is due at the robot's time; \e path is the path being followed. */
                void record(const Robot &robot, const std::vector<Eigen::Vector2d> &path);

                std::size_t frames() const
                {
                    return count_;
                }

            private:
                std::string dir_, worldName_;
                Eigen::Vector2d min_, max_;
                double period_, next_{0.0};
                std::size_t count_{0};
                std::vector<Eigen::Vector2d> driven_;
            };
        } // namespace detail
    }     // namespace nav
} // namespace arcnav

#endif
