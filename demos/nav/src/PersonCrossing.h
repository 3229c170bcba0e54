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

// The scenario: the crossing person meets the first planned path.

#ifndef ARCNAV_NAV_PERSON_CROSSING_
#define ARCNAV_NAV_PERSON_CROSSING_

#include <vector>

#include <Eigen/Core>

#include "arcnav/sim/Person.h"
#include "DecisionLog.h"

namespace arcnav
{
    namespace nav
    {
        namespace detail
        {
            /** \brief Where a person's route crosses a path. */
            struct Crossing
            {
                bool crosses{false};
                Eigen::Vector2d at{0.0, 0.0}; ///< [m]
                double along{0.0};            ///< how far along the path [m]
            };

            /** \brief Finds where the person's route first crosses \e path, ahead of where the person is at \e now,
                and (with \e stop >= 0) makes it stand there for \e stop seconds; decides which. Changing the stop
                point ahead of the person leaves its motion up to now as it was. */
            Crossing scheduleCrossing(sim::CrossingPerson &person, const std::vector<Eigen::Vector2d> &path, double now,
                                      double stop, DecisionLog &decide);
        } // namespace detail
    }     // namespace nav
} // namespace arcnav

#endif
