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

#include "arcnav/control/BlockageMonitor.h"

#include <cmath>
#include <cstdio>
#include <stdexcept>
#include <string>

namespace arcnav
{
    namespace control
    {
        namespace
        {
            std::string stamp(double t, const char *what, double value)
            {
                char buffer[160];
                std::snprintf(buffer, sizeof(buffer), "%.2f s: %s %.2f s", t, what, value);
                return buffer;
            }
        } // namespace

        const char *toString(NavigationAction action)
        {
            switch (action)
            {
                case NavigationAction::Continue:
                    return "continue";
                case NavigationAction::Wait:
                    return "wait";
                case NavigationAction::Replan:
                    return "replan";
                case NavigationAction::Done:
                    return "done";
            }
            return "?";
        }

        BlockageMonitor::BlockageMonitor(double waitTimeout, double resumeDelay)
            : waitTimeout_(waitTimeout), resumeDelay_(resumeDelay)
        {
            if (!std::isfinite(waitTimeout) || waitTimeout < 0.0)
                throw std::invalid_argument("BlockageMonitor: waitTimeout must be a finite number >= 0 [s], got " +
                                            std::to_string(waitTimeout));
            if (!std::isfinite(resumeDelay) || resumeDelay < 0.0)
                throw std::invalid_argument("BlockageMonitor: resumeDelay must be a finite number >= 0 [s], got " +
                                            std::to_string(resumeDelay));
        }

        NavigationAction BlockageMonitor::update(double t, FollowStatus status)
        {
            if (status == FollowStatus::GoalReached)
                return NavigationAction::Done;
            if (status != FollowStatus::Blocked)
            {
                if (!blocked_)
                    return NavigationAction::Continue;
                if (clearSince_ < 0.0)
                    clearSince_ = t;
                if (t - clearSince_ + 1e-9 < resumeDelay_)
                    return NavigationAction::Wait; // clear, but not for long enough yet: hold still
                log_.push_back(stamp(t, "path clear again after waiting", t - blockedSince_));
                blocked_ = false;
                replanRequested_ = false;
                clearSince_ = -1.0;
                return NavigationAction::Continue;
            }
            clearSince_ = -1.0;
            if (!blocked_)
            {
                blocked_ = true;
                blockedSince_ = t;
                ++waits_;
                log_.push_back(stamp(t, "blocked ahead, waiting up to", waitTimeout_));
            }
            if (!replanRequested_ && t - blockedSince_ >= waitTimeout_)
            {
                replanRequested_ = true;
                ++replans_;
                log_.push_back(stamp(t, "still blocked, replanning after waiting", t - blockedSince_));
                return NavigationAction::Replan;
            }
            return NavigationAction::Wait;
        }

        void BlockageMonitor::resetAfterReplan()
        {
            blocked_ = false;
            replanRequested_ = false;
            clearSince_ = -1.0;
        }
    } // namespace control
} // namespace arcnav
