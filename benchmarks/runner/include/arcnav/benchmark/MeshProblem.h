// SE(3) rigid-body planning among mesh obstacles, as in OMPL.app: robot and world meshes read with assimp,
// mesh-vs-mesh collision checking with FCL 0.7 (BVHModel<OBBRSSd>), position bounds from the problem's volume.
#ifndef ARCNAV_BENCHMARK_MESH_PROBLEM_H
#define ARCNAV_BENCHMARK_MESH_PROBLEM_H

#include <memory>
#include <string>
#include <vector>

#include <fcl/geometry/bvh/BVH_model.h>
#include <fcl/math/bv/OBBRSS.h>

#include <ompl/base/State.h>
#include <ompl/base/StateValidityChecker.h>

#include <arcnav/problems/AbstractProblems.h>

#include "arcnav/benchmark/Config.h"

namespace arcnav
{
    namespace benchmark
    {
        /** \brief A triangle soup: every mesh of a file, with the node transforms applied. */
        struct TriangleMesh
        {
            std::vector<fcl::Vector3d> vertices;
            std::vector<fcl::Triangle> triangles;

            /** \brief Smallest and largest vertex coordinates (a mesh must have vertices). */
            fcl::Vector3d lower() const;
            fcl::Vector3d upper() const;
            /** \brief The mesh moved by `offset`. */
            TriangleMesh translated(const fcl::Vector3d &offset) const;
        };

        /** \brief Reads every triangle of a mesh file (any format assimp reads: STL, OBJ, DAE, PLY, ...). Throws
            std::runtime_error with assimp's reason when the file cannot be read or holds no triangles. */
        TriangleMesh loadTriangleMesh(const std::string &path);

        /** \brief Builds FCL's bounding-volume hierarchy of a mesh. */
        std::shared_ptr<fcl::BVHModel<fcl::OBBRSSd>> makeBVH(const TriangleMesh &mesh);

        /** \brief The robot's geometry as the collision checker uses it. OMPL.app's convention: the robot mesh is
            moved so that the centre of its bounding box is the body frame's origin (the state's position). */
        struct RobotGeometry
        {
            TriangleMesh mesh;
            /** \brief Largest distance of a robot vertex from the body frame's origin. */
            double radius{0.0};
            /** \brief Smallest side of the robot's bounding box. */
            double thinnestExtent{0.0};
        };

        /** \brief Centres a robot mesh on its bounding box and measures it. */
        RobotGeometry makeRobotGeometry(const TriangleMesh &mesh);

        /** \brief The most any robot point moves between two states the motion validator checks: a quarter of the
            robot's thinnest extent. */
        double motionCheckDisplacement(const RobotGeometry &robot);

        /** \brief The longest SE(3) motion (state-space distance: position distance plus OMPL's SO(3) distance,
            which is half the rotation angle) that the motion validator leaves unchecked, so that no robot point
            moves by more than motionCheckDisplacement() along it: a point at distance r from the origin moves at
            most |dp| + r * angle = |dp| + 2 r d_SO3 <= max(1, 2 r) d_SE3, so the step is
            motionCheckDisplacement() / max(1, 2 radius). */
        double motionCheckStep(const RobotGeometry &robot);

        /** \brief The clearance a valid state must keep from the world: just over half of
            motionCheckDisplacement(). Every state of a motion between two checked states is within half that
            displacement (per robot point) of one of them, so a motion whose checked states all keep this clearance
            does not touch the world anywhere (the mesh analogue of the abstract problems' inflated boxes). */
        double collisionMargin(const RobotGeometry &robot);

        /** \brief State validity for a rigid body in SE(3): inside the position bounds, no triangle of the robot (at
            the state's pose) intersects a triangle of the world, and the robot keeps at least `margin` from the
            world. Mesh-vs-mesh checks surfaces: a robot entirely inside a closed obstacle is not detected (as in
            OMPL.app), so obstacles in which the robot fits must be avoided. Stateless and thread-safe. */
        class MeshCollisionChecker : public ompl::base::StateValidityChecker
        {
        public:
            /** \brief `world` may be null (no obstacles). */
            MeshCollisionChecker(const ompl::base::SpaceInformationPtr &si,
                                 std::shared_ptr<fcl::BVHModel<fcl::OBBRSSd>> robot,
                                 std::shared_ptr<fcl::BVHModel<fcl::OBBRSSd>> world, double margin = 0.0);

            bool isValid(const ompl::base::State *state) const override;

            /** \brief Distance between robot and world at the state (0 in contact, infinity without a world). */
            double clearance(const ompl::base::State *state) const override;

            /** \brief Whether the robot at the pose (position, rotation) touches the world (the true geometry: no
                margin, bounds not checked). */
            bool collides(const fcl::Transform3d &pose) const;

            /** \brief Distance between robot at the pose and world (0 in contact, infinity without a world). */
            double distance(const fcl::Transform3d &pose) const;

            double margin() const
            {
                return margin_;
            }

        private:
            std::shared_ptr<fcl::BVHModel<fcl::OBBRSSd>> robot_;
            std::shared_ptr<fcl::BVHModel<fcl::OBBRSSd>> world_;
            double margin_;
        };

        /** \brief The pose of an SE(3) state as an FCL transform. */
        fcl::Transform3d poseOf(const ompl::base::State *state);

        /** \brief Builds the SE(3) problem: space with the volume as position bounds, the mesh collision checker,
            with the margin collisionMargin(), DiscreteMotionValidator with the step motionCheckStep(), start, goal and
           the path-length objective (with the threshold if set). Throws ConfigError naming the mesh key for a mesh that
           cannot be read, and std::invalid_argument for a start or goal in collision or outside the volume. */
        problems::Problem makeMeshProblem(const MeshProblemSpec &spec, const std::string &name);
    } // namespace benchmark
} // namespace arcnav

#endif // ARCNAV_BENCHMARK_MESH_PROBLEM_H
