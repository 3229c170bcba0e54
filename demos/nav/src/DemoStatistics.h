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

// The demo's statistics: what the summary reports, from the phases' results.

#ifndef ARCNAV_NAV_DEMO_STATISTICS_
#define ARCNAV_NAV_DEMO_STATISTICS_

#include <vector>

#include "arcnav/ekf/TrajectoryError.h"
#include "arcnav/nav/Navigator.h"
#include "LegPlanner.h"
#include "PathFollowing.h"
#include "PlanAndSmooth.h"
#include "Robot.h"
#include "WorldContact.h"

namespace arcnav
{
    namespace nav
    {
        namespace detail
        {
            /** \brief The localisation errors of a run against the ground truth. */
            struct Accuracy
            {
                std::vector<StampedPose> truth;
                ekf::TrajectoryError ekf, odometry;
            };

            /** \brief The first plan's figures (costs, lengths, the smoother's, clearances) into \e summary. */
            void recordFirstPlan(const PlanAndSmooth &first, DemoSummary &summary);

            /** \brief The driving, contact, mapping and timing figures of the finished run into \e summary. */
            void recordRun(const Robot &robot, const LegPlanner::Timings &timings, const FollowOutcome &follow,
                           const WorldContact &contact, const PersonContact &people, DemoSummary &summary);

            /** \brief The EKF's and odometry's errors and the map's size into \e summary; the errors over time. */
            Accuracy recordAccuracy(const Robot &robot, DemoSummary &summary);
        } // namespace detail
    }     // namespace nav
} // namespace arcnav

#endif
