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

#ifndef OMPL_GEOMETRIC_PLANNERS_BITSTAR2_DATASTRUCTURES_PATHSHORTCUT_
#define OMPL_GEOMETRIC_PLANNERS_BITSTAR2_DATASTRUCTURES_PATHSHORTCUT_

#include "ompl/base/OptimizationObjective.h"
#include "ompl/base/PlannerTerminationCondition.h"
#include "ompl/geometric/PathGeometric.h"
#include "ompl/util/RandomNumbers.h"

namespace ompl
{
    namespace geometric
    {
        namespace bitstar2
        {
            /** \brief Shorten \e path by random shortcuts (Geraerts and Overmars, 2007): \e attempts times, two
                points on the path (each a random fraction along a random segment) are joined by a straight motion
                when it costs less than the path between them and it is valid under the space information's
                motion validator at four times the space's validity-checking resolution: the motion itself, and
                three copies of it shifted by a quarter, a half and three quarters of a checking step, each a
                motion for the validator (with OMPL's discrete validator: every state at four times the
                resolution). The finer check keeps shortcuts, which run close to obstacles by construction, from
                grazing one between the states the validator looks at. Returns the path's cost under \e objective.
                The pieces of the old segments that stay are checked again, both ways. The path's ends do not
                move. No attempt starts once \e ptc holds. */
            base::Cost shortcutPath(PathGeometric &path, const base::OptimizationObjectivePtr &objective,
                                    unsigned int attempts, RNG &rng, const base::PlannerTerminationCondition &ptc);
        } // namespace bitstar2
    }     // namespace geometric
} // namespace ompl

#endif // OMPL_GEOMETRIC_PLANNERS_BITSTAR2_DATASTRUCTURES_PATHSHORTCUT_
