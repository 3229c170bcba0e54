/* Authors: ARC Nav authors. BSD licence, see the repository's LICENSE. */

#ifndef ARCNAV_WORLD_FCL_ENGINE_
#define ARCNAV_WORLD_FCL_ENGINE_

#include <utility>
#include <vector>

#include "arcnav/world/CollisionEngine.h"

namespace fcl
{
    template <typename S>
    class CollisionGeometry;
    template <typename S>
    class CollisionObject;
} // namespace fcl

namespace arcnav
{
    /** \brief The exact engine: the body's own geometry (spheres, a box or a mesh; a point is a sphere of 1 um)
        against an fcl::OcTree built on the CollisionMap, so every occupied voxel (and every unknown one under
        UnknownPolicy::Occupied) is a box. The margin inflates spheres and boxes; meshes are checked as they are. */
    class FclEngine : public CollisionEngine
    {
    public:
        /** \brief Build the FCL octree and the body's geometry. */
        FclEngine(std::shared_ptr<const CollisionMap> map, Body body, double margin = 0.0);
        ~FclEngine() override;

        bool isFree(const Eigen::Isometry3d &T_world_body) const override;
        /** \brief FCL's distance from the body to the octree (slow; 0 when in collision). */
        double clearance(const Eigen::Isometry3d &T_world_body) const override;
        bool hasCheapClearance() const override
        {
            return false;
        }
        std::string name() const override
        {
            return "exact";
        }

    private:
        std::shared_ptr<fcl::CollisionObject<double>> tree_;
        std::vector<std::pair<std::shared_ptr<fcl::CollisionGeometry<double>>, Eigen::Isometry3d>> parts_;
    };
} // namespace arcnav

#endif
