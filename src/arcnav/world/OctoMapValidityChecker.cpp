/* Authors: ARC Nav authors. BSD licence, see the repository's LICENSE. */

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
