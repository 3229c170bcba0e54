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

#include "arcnav/ekf/InputGuard.h"

#include <cmath>
#include <limits>
#include <sstream>
#include <stdexcept>

namespace arcnav
{
    namespace ekf
    {
        InputGuard::InputGuard(std::string name, double maxAhead)
            : name_(std::move(name)), maxAhead_(maxAhead), last_(-std::numeric_limits<double>::infinity())
        {
            if (!(maxAhead >= 0.0) || !std::isfinite(maxAhead))
                throw std::invalid_argument("InputGuard: maxAhead must be a finite number of seconds >= 0");
        }

        InputProblem InputGuard::check(double stamp, bool finite, double now, const Report &report)
        {
            InputProblem problem = InputProblem::None;
            std::size_t *count = nullptr;
            std::ostringstream what;
            if (!finite || !std::isfinite(stamp))
            {
                problem = InputProblem::NonFinite;
                count = &counts_.nonFinite;
                what << "a sample with a non-finite stamp, value or variance";
            }
            else if (stamp < last_)
            {
                problem = InputProblem::StampBack;
                count = &counts_.stampBack;
                what << "a sample stamped " << stamp << " s, before its last one (" << last_ << " s)";
            }
            else if (stamp > now + maxAhead_)
            {
                problem = InputProblem::StampAhead;
                count = &counts_.stampAhead;
                what << "a sample stamped " << stamp << " s, more than " << maxAhead_ << " s ahead of the clock ("
                     << now << " s)";
            }
            if (problem == InputProblem::None)
            {
                last_ = stamp;
                return problem;
            }
            if ((*count)++ == 0 && report)
                report(name_ + ": rejected " + what.str() + "; further ones are counted, not reported");
            return problem;
        }

        InputProblem InputGuard::check(const OdometryTwist &m, double now, const Report &report)
        {
            return check(m.t, allFinite(m), now, report);
        }

        InputProblem InputGuard::check(const ImuSample &m, double now, const Report &report)
        {
            return check(m.t, allFinite(m), now, report);
        }

        bool allFinite(const OdometryTwist &m)
        {
            return m.v_base.allFinite() && m.w_base.allFinite() && m.variance.allFinite();
        }

        bool allFinite(const ImuSample &m)
        {
            return m.q_world_imu.coeffs().allFinite() && m.w_imu.allFinite() && m.a_imu.allFinite() &&
                   m.varOrientation.allFinite() && m.varAngularVelocity.allFinite() &&
                   m.varLinearAcceleration.allFinite();
        }
    } // namespace ekf
} // namespace arcnav
