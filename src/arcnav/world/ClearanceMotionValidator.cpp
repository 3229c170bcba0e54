/* Authors: ARC Nav authors. BSD licence, see the repository's LICENSE. */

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
