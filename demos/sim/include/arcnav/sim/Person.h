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

#ifndef ARCNAV_SIM_PERSON_
#define ARCNAV_SIM_PERSON_

#include <Eigen/Core>

#include <limits>
#include <string>
#include <vector>

namespace arcnav
{
    namespace sim
    {
        /** \brief A person, modelled as a vertical cylinder, walking along the segment start -> end at constant
            speed from startTime on; back and forth when pingPong, else stopping at the end. Optionally the person
            stops at a fraction of the segment (first pass) for stopDuration seconds (infinity: for good), e.g. to
            stand in the robot's way. With a \e route of two or more points the person is a walker instead: it
            stands at route[0] until startTime, then walks the route's legs at \e speed, standing \e pauses[i]
            seconds at route[i] (it stops, then turns to the next leg); with pingPong it walks the route back and
            starts again, else it stays at the last point. Position is a pure function of time. */
        struct CrossingPerson
        {
            std::string name = "person";                           ///< for diagnostics
            Eigen::Vector2d start_world = Eigen::Vector2d::Zero(); ///< segment start [m]
            Eigen::Vector2d end_world = Eigen::Vector2d(1.0, 0.0); ///< segment end [m]
            double speed = 1.0;                                    ///< walking speed [m/s], > 0
            double startTime = 0.0;                                ///< when it starts walking [s]
            bool pingPong = true;                                  ///< walk back and forth
            double radius = 0.25;                                  ///< [m]
            double height = 1.75;                                  ///< [m]
            /** \brief Where to stop, as a fraction of the segment in [0, 1]; negative: never stops. */
            double stopAtFraction = -1.0;
            /** \brief How long to stand still there [s]. */
            double stopDuration = std::numeric_limits<double>::infinity();

            /** \brief A walker's route (two or more points, else the segment start -> end) [m]. */
            std::vector<Eigen::Vector2d> route;
            /** \brief How long it stands at each route point [s] (missing ones: 0). */
            std::vector<double> pauses;

            /** \brief Position of the axis at time t [s]. */
            Eigen::Vector2d position(double t) const;
            /** \brief Velocity at time t [m/s] (zero while standing). */
            Eigen::Vector2d velocity(double t) const;
            /** \brief Distance walked along the path at time t [m] (not folded by pingPong). */
            double distanceWalked(double t) const;
        };
    } // namespace sim
} // namespace arcnav

#endif
