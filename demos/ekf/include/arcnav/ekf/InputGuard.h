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

#ifndef ARCNAV_EKF_INPUT_GUARD_
#define ARCNAV_EKF_INPUT_GUARD_

#include <cstddef>
#include <functional>
#include <string>

#include "arcnav/common/Messages.h"

namespace arcnav
{
    namespace ekf
    {
        /** \brief Why InputGuard refused a sample. */
        enum class InputProblem
        {
            None,       ///< accepted
            NonFinite,  ///< a stamp, value or variance is NaN or infinite
            StampBack,  ///< stamped before the sensor's last accepted sample (a clock that jumped back)
            StampAhead, ///< stamped further ahead of the receiver's clock than allowed (a clock that jumped forward)
        };

        /** \brief How many samples a guard refused, by problem. */
        struct InputCounts
        {
            std::size_t nonFinite = 0, stampBack = 0, stampAhead = 0;
            std::size_t total() const
            {
                return nonFinite + stampBack + stampAhead;
            }
        };

        /** \brief The check a sensor's samples pass before they reach the filter: finite values, and stamps that
            neither go back behind the sensor's last accepted one nor run ahead of the receiver's clock by more than
            \e maxAhead. The Estimator would re-filter a sample from the past or jump its state to a sample from the
            future; one bad stamp would then drag every later sample along. A refused sample changes nothing, and the
            first refusal of each problem is reported (once: a sensor that fails at 200 Hz must not flood the log);
            the rest are counted. */
        class InputGuard
        {
        public:
            using Report = std::function<void(const std::string &)>;

            /** \brief A guard for the sensor \e name (in reports); \e maxAhead [s] >= 0. */
            explicit InputGuard(std::string name, double maxAhead = 0.5);

            /** \brief Checks a sample stamped \e stamp whose fields are all finite when \e finite, received at \e now
                on the receiver's clock. Returns InputProblem::None when the sample may be fused. */
            InputProblem check(double stamp, bool finite, double now, const Report &report = {});
            InputProblem check(const OdometryTwist &m, double now, const Report &report = {});
            InputProblem check(const ImuSample &m, double now, const Report &report = {});

            const InputCounts &counts() const
            {
                return counts_;
            }
            /** \brief The stamp of the last accepted sample (-inf before the first). */
            double lastAccepted() const
            {
                return last_;
            }

        private:
            std::string name_;
            double maxAhead_;
            double last_;
            InputCounts counts_;
        };

        /** \brief Whether every field of the message is finite (an IMU's "no orientation" -1 variance is finite). */
        bool allFinite(const OdometryTwist &m);
        bool allFinite(const ImuSample &m);
    } // namespace ekf
} // namespace arcnav

#endif
