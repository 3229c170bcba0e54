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

#ifndef ARCNAV_WORLD_CLEARANCE_MOTION_VALIDATOR_
#define ARCNAV_WORLD_CLEARANCE_MOTION_VALIDATOR_

#include <atomic>
#include <memory>

#include <ompl/base/MotionValidator.h>

#include "arcnav/world/DistanceFieldEngine.h"
#include "arcnav/world/StateSpaces.h"

namespace arcnav
{
    /** \brief Motion validator whose step is tied to the map and the body: no point of the body moves more than
        half a voxel between two checked states (a rotation by a radian moves a point by up to the body's bounding
        radius). With a distance field it skips checks: where the field gives a clearance c beyond the margin, the
        next c metres of body motion are free without any check, because no body point can reach an obstacle. */
    class ClearanceMotionValidator : public ompl::base::MotionValidator
    {
    public:
        /** \brief \e field may be null (then every step is checked with the space's validity checker). */
        ClearanceMotionValidator(const ompl::base::SpaceInformationPtr &si,
                                 std::shared_ptr<const DistanceFieldEngine> field, SpaceKind kind, double height,
                                 double bodyRadius, double resolution, double margin);

        bool checkMotion(const ompl::base::State *s1, const ompl::base::State *s2) const override;
        bool checkMotion(const ompl::base::State *s1, const ompl::base::State *s2,
                         std::pair<ompl::base::State *, double> &lastValid) const override;

        /** \brief Largest displacement (m) of any body point along the motion from \e s1 to \e s2. */
        double bodyDisplacement(const ompl::base::State *s1, const ompl::base::State *s2) const;

        /** \brief Body-point displacement (m) between two checked states: half the map resolution. */
        double step() const
        {
            return step_;
        }

        /** \brief States checked with the validity checker so far. */
        std::size_t statesChecked() const
        {
            return checked_;
        }

        /** \brief Checks skipped because the distance field proved a stretch free. */
        std::size_t stretchesSkipped() const
        {
            return skipped_;
        }

    private:
        bool walk(const ompl::base::State *s1, const ompl::base::State *s2, double *lastValidFraction) const;

        std::shared_ptr<const DistanceFieldEngine> field_;
        SpaceKind kind_;
        double height_;
        double bodyRadius_;
        double step_;
        double margin_;
        mutable std::atomic<std::size_t> checked_{0};
        mutable std::atomic<std::size_t> skipped_{0};
    };
} // namespace arcnav

#endif
