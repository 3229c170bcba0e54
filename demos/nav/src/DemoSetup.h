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

// The demo's option validation.

#ifndef ARCNAV_NAV_DEMO_SETUP_
#define ARCNAV_NAV_DEMO_SETUP_

#include <Eigen/Core>

#include "arcnav/nav/Navigator.h"
#include "arcnav/sim/DiffDriveSimulator.h"
#include "arcnav/sim/World.h"

namespace arcnav
{
    namespace nav
    {
        namespace detail
        {
            /** \brief The demo's checked inputs: the world (its person is scheduled on the first path), where the
                robot starts and goes, the budgets. */
            struct DemoSetup
            {
                sim::World world, staticWorld;
                Pose2 start;
                Eigen::Vector2d goal{0.0, 0.0};
                double planTime{3.0};   ///< per plan [s]
                double maxDrive{150.0}; ///< give up following after this [s]
            };

            /** \brief Check every option of \e options before the long work and create the output folder. Throws
                arcnav::Error naming the option. */
            DemoSetup checkDemoOptions(const DemoOptions &options);
        } // namespace detail
    }     // namespace nav
} // namespace arcnav

#endif
