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

// The scripted drive that maps the surroundings before the first plan and at each waypoint.

#ifndef ARCNAV_NAV_MAPPING_DRIVE_
#define ARCNAV_NAV_MAPPING_DRIVE_

#include "arcnav/nav/Navigator.h"
#include "arcnav/sim/World.h"
#include "Robot.h"

namespace arcnav
{
    namespace nav
    {
        namespace detail
        {
            /** \brief A scripted mapping drive: turn on the spot a full circle and \e heading more, drive ahead up
                to \e forward metres, turn a full circle and \e lastTurn more. */
            struct MappingDrive
            {
                double heading{0.0}; ///< [rad], relative to the start heading
                double forward{2.5}; ///< [m]
                bool secondTurn{true};
                double lastTurn{0.0}; ///< [rad]
            };

            /** \brief Seconds between map frames on a mapping drive: 0.25 with the downscaled camera, else 0.2. */
            double mapFramePeriod(bool shortMode);

            /** \brief How far (m, at most \e wanted) the robot can drive straight ahead with its footprint plus
                \e margin over free cells of the current map's body-band slice (unknown counts as blocked). */
            double freeAhead(const Robot &robot, double wanted, double margin);

            /** \brief Drive \e drive, inserting a map frame every \e framePeriod seconds; the straight leg goes no
                farther than freeAhead() after the first turn. Returns the metres driven ahead. */
            double mappingDrive(Robot &robot, const sim::World &world, const MappingDrive &drive, double framePeriod,
                                const Progress &progress);
        } // namespace detail
    }     // namespace nav
} // namespace arcnav

#endif
