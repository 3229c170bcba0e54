/* Authors: ARC Nav authors. BSD licence, see the repository's LICENSE. */

#ifndef ARCNAV_WORLD_OCTOMAP_VALIDITY_CHECKER_
#define ARCNAV_WORLD_OCTOMAP_VALIDITY_CHECKER_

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
