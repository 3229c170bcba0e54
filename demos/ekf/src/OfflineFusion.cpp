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

#include "arcnav/ekf/OfflineFusion.h"

#include "arcnav/common/Error.h"

#include <algorithm>
#include <cmath>
#include <tuple>

namespace arcnav
{
    namespace ekf
    {
        namespace
        {
            struct Event
            {
                double t;
                std::size_t recording;
                std::size_t index;
            };
        } // namespace

        FusionResult fuseRecordings(const EkfConfig &config, const std::vector<SensorRecording> &recordings)
        {
            std::vector<Event> events;
            for (std::size_t r = 0; r < recordings.size(); ++r)
            {
                const SensorRecording &rec = recordings[r];
                const std::size_t n = rec.sensor.type == SensorType::Odometry ? rec.odometry.size() : rec.imu.size();
                for (std::size_t i = 0; i < n; ++i)
                    events.push_back(
                        {rec.sensor.type == SensorType::Odometry ? rec.odometry[i].t : rec.imu[i].t, r, i});
            }
            std::stable_sort(events.begin(), events.end(),
                             [](const Event &a, const Event &b)
                             { return std::tie(a.t, a.recording) < std::tie(b.t, b.recording); });

            FusionResult result;
            if (events.empty())
                return result;
            Estimator estimator(config.filter);
            const double period = 1.0 / config.frequency;
            const double t0 = events.front().t;
            std::size_t nextOutput = 0;
            auto emitUpTo = [&](double t)
            {
                // Outputs strictly before t can be written: no later measurement changes them any more.
                for (;; ++nextOutput)
                {
                    const double tOut = t0 + static_cast<double>(nextOutput) * period;
                    if (tOut >= t)
                        break;
                    result.poses.push_back(toStampedPose(tOut, estimator.predictedState(tOut)));
                }
            };

            for (const Event &e : events)
            {
                emitUpTo(e.t);
                const SensorRecording &rec = recordings[e.recording];
                if (rec.sensor.type == SensorType::Odometry)
                {
                    if (auto m = toMeasurement(rec.odometry[e.index], rec.sensor, config.filter.twoDMode))
                        estimator.addMeasurement(*m);
                }
                else
                {
                    const Eigen::Vector3d rpy = estimator.state().segment<3>(ROLL);
                    for (const Measurement &m : toMeasurements(rec.imu[e.index], rec.sensor, config.filter.twoDMode,
                                                               config.gravitationalAcceleration, rpy))
                        estimator.addMeasurement(m);
                }
            }
            emitUpTo(std::nextafter(events.back().t, INFINITY));
            result.statistics = estimator.statistics();
            return result;
        }

        FusionResult fuseFiles(const EkfConfig &config)
        {
            std::vector<SensorRecording> recordings;
            for (const SensorConfig &sensor : config.sensors)
            {
                if (sensor.path.empty())
                    throw Error(config.source, sensor.name,
                                std::string("expected ") + (sensor.type == SensorType::Odometry
                                                                ? "the path of an odometry CSV file"
                                                                : "the path of an IMU CSV file"),
                                "nothing");
                SensorRecording rec;
                rec.sensor = sensor;
                if (sensor.type == SensorType::Odometry)
                    rec.odometry = readOdometryCsv(sensor.path);
                else
                    rec.imu = readImuCsv(sensor.path);
                recordings.push_back(std::move(rec));
            }
            return fuseRecordings(config, recordings);
        }
    } // namespace ekf
} // namespace arcnav
