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

#ifndef ARCNAV_WORLD_OCTO_MAP_VALIDITY_CHECKER_
#define ARCNAV_WORLD_OCTO_MAP_VALIDITY_CHECKER_

#include <ompl/base/StateValidityChecker.h>

#include "arcnav/world/CollisionEngine.h"
#include "arcnav/world/StateSpaces.h"

namespace arcnav
{
    /** \brief OMPL validity checker over a CollisionEngine: a state is valid when it is inside the space's bounds,
        its body origin is inside the map's bounds, and the engine calls the body free. */
    class OctoMapValidityChecker : public ompl::base::StateValidityChecker
    {
    public:
        /** \brief Check states of \e kind with \e engine; \e height is the body frame's z for SE2. */
        OctoMapValidityChecker(const ompl::base::SpaceInformationPtr &si, CollisionEnginePtr engine, SpaceKind kind,
                               double height = 0.0);

        bool isValid(const ompl::base::State *state) const override;

        /** \brief Distance (m) from the body to the nearest obstacle beyond the margin (a lower bound for the fast
            engine); 0 or less when invalid. */
        double clearance(const ompl::base::State *state) const override;

        /** \brief The body pose of \e state. */
        Eigen::Isometry3d pose(const ompl::base::State *state) const
        {
            return poseFromState(kind_, state, height_);
        }

        /** \brief The engine used. */
        const CollisionEngine &engine() const
        {
            return *engine_;
        }

    private:
        bool insideMap(const Eigen::Isometry3d &T_world_body) const;

        CollisionEnginePtr engine_;
        SpaceKind kind_;
        double height_;
    };
} // namespace arcnav

#endif
