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

#ifndef ARCNAV_SIM_SAFETY_LIDAR_
#define ARCNAV_SIM_SAFETY_LIDAR_

#include <cstdint>
#include <random>

#include "arcnav/common/Messages.h"
#include "arcnav/sim/World.h"

namespace arcnav
{
    namespace sim
    {
        /** \brief Settings of SafetyLidar: a planar safety laser scanner as mobile bases of this size carry low at
            the front of the base, here on the robot's axis with a 360 degree view (two scanners back to back). */
        struct SafetyLidarParams
        {
            double height = 0.20;     ///< scan plane above the floor [m]
            int beams = 360;          ///< beams over 360 degrees
            double rangeMin = 0.32;   ///< returns nearer are the robot's own body [m] (its radius is 0.30 m)
            double rangeMax = 8.0;    ///< [m]
            double rangeNoise = 0.01; ///< standard deviation of the range [m]
            std::uint32_t seed = 7;   ///< noise seed
        };

        /** \brief Ray casts a planar scan in a World (people at the scan's time) from a base pose. */
        class SafetyLidar
        {
        public:
            explicit SafetyLidar(const SafetyLidarParams &params = SafetyLidarParams());

            /** \brief The scan at time \e t from the base at \e pose_world (true pose). */
            LaserScan scan(const World &world, const Pose2 &pose_world, double t);

            const SafetyLidarParams &params() const
            {
                return params_;
            }

        private:
            SafetyLidarParams params_;
            std::mt19937 rng_;
        };
    } // namespace sim
} // namespace arcnav

#endif
