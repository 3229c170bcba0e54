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

#include "arcnav/world/ClearanceMotionValidator.h"

#include <cmath>

#include <ompl/base/SpaceInformation.h>
#include <ompl/base/spaces/SE2StateSpace.h>
#include <ompl/base/spaces/SE3StateSpace.h>

namespace arcnav
{
    namespace ob = ompl::base;

    ClearanceMotionValidator::ClearanceMotionValidator(const ob::SpaceInformationPtr &si,
                                                       std::shared_ptr<const DistanceFieldEngine> field, SpaceKind kind,
                                                       double height, double bodyRadius, double resolution,
                                                       double margin)
        : ob::MotionValidator(si), field_(std::move(field)), kind_(kind), height_(height), bodyRadius_(bodyRadius),
          step_(0.5 * resolution), margin_(margin)
    {
    }

    double ClearanceMotionValidator::bodyDisplacement(const ob::State *s1, const ob::State *s2) const
    {
        const Eigen::Isometry3d a = poseFromState(kind_, s1, height_), b = poseFromState(kind_, s2, height_);
        const double translation = (a.translation() - b.translation()).norm();
        double angle = 0.0;
        if (kind_ != SpaceKind::R3)
            angle = Eigen::AngleAxisd(a.linear().transpose() * b.linear()).angle();
        // Interpolation is linear in position and in angle, so a body point moves at most this far.
        return translation + bodyRadius_ * std::abs(angle);
    }

    bool ClearanceMotionValidator::walk(const ob::State *s1, const ob::State *s2, double *lastValidFraction) const
    {
        const double length = bodyDisplacement(s1, s2);
        *lastValidFraction = 0.0;
        ob::State *state = si_->allocState();
        si_->copyState(state, s1);
        double t = 0.0;
        bool ok = true;
        while (true)
        {
            double advance = step_;
            bool proven = false;
            if (field_)
            {
                const double c = field_->clearance(poseFromState(kind_, state, height_)) - margin_;
                if (c > step_)
                {
                    // A motion shorter than the clearance keeps every body point off every obstacle.
                    advance = c * (1.0 - 1e-9);
                    proven = true;
                }
            }
            const double next = length > 0.0 ? t + advance / length : 1.0;
            if (next >= 1.0)
            {
                ++checked_;
                ok = si_->isValid(s2);
                if (ok)
                    *lastValidFraction = 1.0;
                break;
            }
            si_->getStateSpace()->interpolate(s1, s2, next, state);
            if (proven)
                ++skipped_;
            else
            {
                ++checked_;
                if (!si_->isValid(state))
                {
                    ok = false;
                    break;
                }
            }
            t = next;
            *lastValidFraction = t;
        }
        si_->freeState(state);
        return ok;
    }

    bool ClearanceMotionValidator::checkMotion(const ob::State *s1, const ob::State *s2) const
    {
        double fraction;
        const bool ok = walk(s1, s2, &fraction);
        if (ok)
            ++valid_;
        else
            ++invalid_;
        return ok;
    }

    bool ClearanceMotionValidator::checkMotion(const ob::State *s1, const ob::State *s2,
                                               std::pair<ob::State *, double> &lastValid) const
    {
        double fraction;
        const bool ok = walk(s1, s2, &fraction);
        if (!ok)
        {
            lastValid.second = fraction;
            if (lastValid.first != nullptr)
                si_->getStateSpace()->interpolate(s1, s2, fraction, lastValid.first);
            ++invalid_;
        }
        else
            ++valid_;
        return ok;
    }
} // namespace arcnav
