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

#ifndef ARCNAV_EKF_OFFLINE_FUSION_
#define ARCNAV_EKF_OFFLINE_FUSION_

#include "arcnav/ekf/Config.h"
#include "arcnav/ekf/Estimator.h"
#include "arcnav/ekf/SensorCsv.h"

#include <vector>

namespace arcnav
{
    namespace ekf
    {
        /** \brief The recorded messages of one configured sensor. */
        struct SensorRecording
        {
            SensorConfig sensor;                 ///< its config
            std::vector<OdometryTwist> odometry; ///< used when sensor.type == Odometry
            std::vector<ImuSample> imu;          ///< used when sensor.type == Imu
        };

        /** \brief Result of a run over recorded data. */
        struct FusionResult
        {
            std::vector<StampedPose> poses; ///< the estimate at `frequency` Hz
            EstimatorStatistics statistics; ///< what the estimator did
        };

        /** \brief Feeds all recordings, merged by time stamp, through an Estimator and samples the estimate at
            config.frequency from the first measurement to the last. */
        FusionResult fuseRecordings(const EkfConfig &config, const std::vector<SensorRecording> &recordings);

        /** \brief Reads each sensor's CSV file (SensorConfig::path) and fuses them. Throws arcnav::Error when a sensor
            has no path or a file is bad. */
        FusionResult fuseFiles(const EkfConfig &config);
    } // namespace ekf
} // namespace arcnav

#endif
