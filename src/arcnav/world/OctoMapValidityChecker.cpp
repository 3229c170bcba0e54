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

#include "arcnav/world/OctoMapValidityChecker.h"

#include <ompl/base/SpaceInformation.h>

namespace arcnav
{
    OctoMapValidityChecker::OctoMapValidityChecker(const ompl::base::SpaceInformationPtr &si, CollisionEnginePtr engine,
                                                   SpaceKind kind, double height)
        : ompl::base::StateValidityChecker(si), engine_(std::move(engine)), kind_(kind), height_(height)
    {
        specs_.clearanceComputationType = ompl::base::StateValidityCheckerSpecs::BOUNDED_APPROXIMATE;
    }

    bool OctoMapValidityChecker::insideMap(const Eigen::Isometry3d &T_world_body) const
    {
        return engine_->map().bounds().contains(T_world_body.translation());
    }

    bool OctoMapValidityChecker::isValid(const ompl::base::State *state) const
    {
        if (!si_->satisfiesBounds(state))
            return false;
        const Eigen::Isometry3d T_world_body = pose(state);
        return insideMap(T_world_body) && engine_->isFree(T_world_body);
    }

    double OctoMapValidityChecker::clearance(const ompl::base::State *state) const
    {
        const Eigen::Isometry3d T_world_body = pose(state);
        if (!si_->satisfiesBounds(state) || !insideMap(T_world_body))
            return 0.0;
        return engine_->clearance(T_world_body) - engine_->margin();
    }
} // namespace arcnav
