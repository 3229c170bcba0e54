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

#include "SensorFaults.h"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <limits>

#include "arcnav/common/Error.h"

namespace arcnav
{
    namespace nav
    {
        namespace
        {
            constexpr SensorFault::Kind allKinds[] = {
                SensorFault::Kind::ImuNonFinite,  SensorFault::Kind::OdometryNonFinite,
                SensorFault::Kind::StampBack,     SensorFault::Kind::StampAhead,
                SensorFault::Kind::ImuMissing,    SensorFault::Kind::OdometryMissing,
                SensorFault::Kind::CameraMissing, SensorFault::Kind::DepthNaN,
                SensorFault::Kind::DepthZero,     SensorFault::Kind::DepthMax};

            /** How far a jumping clock jumps [s]. */
            constexpr double stampJump = 5.0;

            /** A number of seconds from the whole of \e text, or NaN. */
            double seconds(const std::string &text)
            {
                char *end = nullptr;
                const double v = text.empty() ? NAN : std::strtod(text.c_str(), &end);
                return end && *end == '\0' && std::isfinite(v) ? v : NAN;
            }
        } // namespace

        const char *toString(SensorFault::Kind kind)
        {
            switch (kind)
            {
                case SensorFault::Kind::ImuNonFinite:
                    return "imu-nan";
                case SensorFault::Kind::OdometryNonFinite:
                    return "odom-nan";
                case SensorFault::Kind::StampBack:
                    return "stamp-back";
                case SensorFault::Kind::StampAhead:
                    return "stamp-ahead";
                case SensorFault::Kind::ImuMissing:
                    return "imu-missing";
                case SensorFault::Kind::OdometryMissing:
                    return "odom-missing";
                case SensorFault::Kind::CameraMissing:
                    return "camera-missing";
                case SensorFault::Kind::DepthNaN:
                    return "depth-nan";
                case SensorFault::Kind::DepthZero:
                    return "depth-zero";
                case SensorFault::Kind::DepthMax:
                    return "depth-max";
            }
            return "?";
        }

        SensorFault parseSensorFault(const std::string &text, const std::string &input)
        {
            std::string kinds;
            for (const SensorFault::Kind k : allKinds)
                kinds += std::string(kinds.empty() ? "" : ", ") + toString(k);
            const std::size_t at = text.find('@'), plus = text.find('+', at == std::string::npos ? 0 : at);
            if (at == std::string::npos || plus == std::string::npos)
                throw Error(input, "fault", "expected KIND@START+DURATION (seconds), e.g. imu-nan@18+2",
                            "'" + text + "'");
            const std::string name = text.substr(0, at);
            const double start = seconds(text.substr(at + 1, plus - at - 1)), duration = seconds(text.substr(plus + 1));
            for (const SensorFault::Kind k : allKinds)
                if (name == toString(k))
                {
                    if (!(start >= 0.0))
                        throw Error(input, "start", "expected a start time in seconds >= 0", "'" + text + "'");
                    if (!(duration > 0.0))
                        throw Error(input, "duration", "expected a duration in seconds > 0", "'" + text + "'");
                    return {k, start, duration};
                }
            throw Error(input, "kind", "expected one of " + kinds, "'" + name + "'");
        }

        namespace detail
        {
            bool SensorFaults::active(SensorFault::Kind kind, double t) const
            {
                return std::any_of(faults_.begin(), faults_.end(),
                                   [&](const SensorFault &f) { return f.kind == kind && f.active(t); });
            }

            template <class Message>
            void SensorFaults::stamps(std::vector<Message> &messages, double t) const
            {
                const double shift = active(SensorFault::Kind::StampBack, t)    ? -stampJump
                                     : active(SensorFault::Kind::StampAhead, t) ? stampJump
                                                                                : 0.0;
                for (auto &m : messages)
                    m.t += shift;
            }

            void SensorFaults::apply(std::vector<OdometryTwist> &odometry, double t) const
            {
                if (active(SensorFault::Kind::OdometryMissing, t))
                    odometry.clear();
                if (active(SensorFault::Kind::OdometryNonFinite, t))
                    for (auto &m : odometry)
                        m.v_base.x() = std::numeric_limits<double>::quiet_NaN();
                stamps(odometry, t);
            }

            void SensorFaults::apply(std::vector<ImuSample> &imu, double t) const
            {
                if (active(SensorFault::Kind::ImuMissing, t))
                    imu.clear();
                if (active(SensorFault::Kind::ImuNonFinite, t))
                    for (auto &m : imu)
                    {
                        m.w_imu.z() = std::numeric_limits<double>::quiet_NaN();
                        m.a_imu.x() = std::numeric_limits<double>::infinity();
                    }
                stamps(imu, t);
            }

            bool SensorFaults::apply(DepthImage &frame, double t) const
            {
                if (active(SensorFault::Kind::CameraMissing, t))
                    return false;
                if (active(SensorFault::Kind::DepthZero, t))
                    std::fill(frame.metres.begin(), frame.metres.end(), 0.0f);
                if (active(SensorFault::Kind::DepthMax, t))
                    std::fill(frame.metres.begin(), frame.metres.end(), 65.535f);
                if (active(SensorFault::Kind::DepthNaN, t))
                    for (std::size_t i = 0; i < frame.metres.size(); i += 2)
                        frame.metres[i] = std::numeric_limits<float>::quiet_NaN();
                return true;
            }
        } // namespace detail
    }     // namespace nav
} // namespace arcnav
