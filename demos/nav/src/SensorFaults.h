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

// Bad sensor data injected into a run (DemoOptions::faults): what the simulated drivers hand the stack.

#ifndef ARCNAV_NAV_SENSOR_FAULTS_
#define ARCNAV_NAV_SENSOR_FAULTS_

#include <vector>

#include "arcnav/common/Image.h"
#include "arcnav/common/Messages.h"
#include "arcnav/nav/Navigator.h"

namespace arcnav
{
    namespace nav
    {
        namespace detail
        {
            /** \brief The faults of a run, applied to the messages and frames of their time windows (by the
                simulated time at which each was produced). */
            class SensorFaults
            {
            public:
                explicit SensorFaults(std::vector<SensorFault> faults = {}) : faults_(std::move(faults))
                {
                }

                /** \brief Spoils or drops the samples produced at time \e t. */
                void apply(std::vector<OdometryTwist> &odometry, double t) const;
                void apply(std::vector<ImuSample> &imu, double t) const;
                /** \brief Spoils the frame taken at \e t; false when the camera gives no frame then. */
                bool apply(DepthImage &frame, double t) const;

            private:
                bool active(SensorFault::Kind kind, double t) const;
                template <class Message>
                void stamps(std::vector<Message> &messages, double t) const;

                std::vector<SensorFault> faults_;
            };
        } // namespace detail
    }     // namespace nav
} // namespace arcnav

#endif
