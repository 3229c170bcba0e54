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

#ifndef ARCNAV_CONTROL_BLOCKAGE_MONITOR_
#define ARCNAV_CONTROL_BLOCKAGE_MONITOR_

#include "arcnav/control/PathFollower.h"

#include <string>
#include <vector>

namespace arcnav
{
    namespace control
    {
        /** \brief What the navigation loop should do after a control step. */
        enum class NavigationAction
        {
            Continue, ///< drive on (or keep turning)
            Wait,     ///< blocked: hold still and wait for the way to clear
            Replan,   ///< blocked for longer than the timeout: plan again on the updated map
            Done      ///< the goal is reached
        };

        /** \brief Name of an action, for logs. */
        const char *toString(NavigationAction action);

        /** \brief The stop-wait-replan rule in one place: a follower reporting Blocked starts a wait; the wait ends
            when the way has been clear for resumeDelay (a person stepping out of the way is not followed by the robot
            at once, and a blockage that flickers with the follower's speed-dependent look-ahead stays one wait); a
            wait longer than waitTimeout asks for a replan (once per blockage); every change is logged with its time.
         */
        class BlockageMonitor
        {
        public:
            /** \brief \a waitTimeout and \a resumeDelay in seconds, both >= 0 (else std::invalid_argument). */
            explicit BlockageMonitor(double waitTimeout = 5.0, double resumeDelay = 0.5);

            /** \brief Feeds the follower's status at time \a t [s]; returns what to do. */
            NavigationAction update(double t, FollowStatus status);

            /** \brief Call after replanning: the next Blocked starts a new wait. */
            void resetAfterReplan();

            /** \brief Number of waits started. */
            int waits() const
            {
                return waits_;
            }
            /** \brief Number of replans requested. */
            int replans() const
            {
                return replans_;
            }
            /** \brief The decisions, one line each ("12.35 s: blocked, waiting (timeout 5 s)"). */
            const std::vector<std::string> &log() const
            {
                return log_;
            }

            /** \brief The wait timeout [s]. */
            double waitTimeout() const
            {
                return waitTimeout_;
            }

        private:
            double waitTimeout_;
            double resumeDelay_;
            bool blocked_ = false;         ///< in a wait (blocked, or clear for less than resumeDelay)
            bool replanRequested_ = false; ///< this wait has asked for its replan
            double blockedSince_ = 0.0;    ///< start of the wait
            double clearSince_ = -1.0;     ///< start of the current clear stretch inside a wait (< 0: blocked now)
            int waits_ = 0;
            int replans_ = 0;
            std::vector<std::string> log_;
        };
    } // namespace control
} // namespace arcnav

#endif
