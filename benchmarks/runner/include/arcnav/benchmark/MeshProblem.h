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

// Rigid-body planning among mesh obstacles, as in OMPL.app: SE(3) or SE(2) (OMPL.app's 2D problems), robot and world
// meshes read with arcnav::loadTriangleMesh (MeshImport::OmplApp), mesh-vs-mesh collision checking with FCL 0.7
// (BVHModel<OBBRSSd>), position bounds from the problem's volume.
#ifndef ARCNAV_BENCHMARK_MESH_PROBLEM_
#define ARCNAV_BENCHMARK_MESH_PROBLEM_

#include <memory>
#include <string>
#include <vector>

#include <fcl/geometry/bvh/BVH_model.h>
#include <fcl/math/bv/OBBRSS.h>

#include <ompl/base/MotionValidator.h>
#include <ompl/base/State.h>
#include <ompl/base/StateValidityChecker.h>

#include <arcnav/problems/AbstractProblems.h>

#include "arcnav/common/Mesh.h"

#include "arcnav/benchmark/Config.h"

namespace arcnav
{
    namespace benchmark
    {
        /** \brief Builds FCL's bounding-volume hierarchy of a mesh. */
        std::shared_ptr<fcl::BVHModel<fcl::OBBRSSd>> makeBVH(const TriangleMesh &mesh);

        /** \brief OMPL.app's robot origin: the mean of the mesh's vertices (RigidBodyGeometry::getRobotCenter; the
            vertices as assimp gives them with OMPL.app's post-processing, MeshImport::OmplApp), with z = 0 for
            planar problems. The start and goal poses of a .cfg are poses of this point. */
        fcl::Vector3d robotOrigin(const TriangleMesh &mesh, bool planar);

        /** \brief The robot's geometry as the collision checker uses it: the mesh moved so that robotOrigin() is the
            body frame's origin (the state's position). */
        struct RobotGeometry
        {
            TriangleMesh mesh;
            /** \brief Largest distance of a robot vertex from the body frame's origin. */
            double radius{0.0};
            /** \brief Smallest side of the robot's bounding box. */
            double thinnestExtent{0.0};
        };

        /** \brief Moves a robot mesh to its origin (robotOrigin()) and measures it. */
        RobotGeometry makeRobotGeometry(const TriangleMesh &mesh, bool planar = false);

        /** \brief Conservative checking: the most any robot point moves between two states the motion validator
            checks, a quarter of the robot's thinnest extent. */
        double motionCheckDisplacement(const RobotGeometry &robot);

        /** \brief Conservative checking: the longest motion (state-space distance) that the motion validator leaves
            unchecked, so that no robot point moves by more than motionCheckDisplacement() along it. In SE(3) and
            SE(2) the distance is the position distance plus the rotation's (OMPL's SO(3) distance is half the
            rotation angle; SE(2) weighs its angle by 0.5), so a point at distance r from the origin moves at most
            |dp| + r * angle <= max(1, 2 r) d, and the step is motionCheckDisplacement() / max(1, 2 radius). Along a
            car's curve of length L (turning radius rho) it moves at most L (1 + r / rho): pass `turningRadius`. */
        double motionCheckStep(const RobotGeometry &robot, double turningRadius = 0.0);

        /** \brief Conservative checking: the clearance a valid state keeps from the world, just over half of
            motionCheckDisplacement(). Every state of a motion between two checked states is within half that
            displacement (per robot point) of one of them, so a motion whose checked states all keep this clearance
            does not touch the world anywhere. */
        double collisionMargin(const RobotGeometry &robot);

        /** \brief State validity for a rigid body in SE(3) or SE(2) (any space whose states are SE(2) states, such
            as Dubins and Reeds-Shepp): inside the space's bounds, no triangle of the robot (at the state's pose)
            intersects a triangle of the world, and, if `margin` > 0, the robot keeps at least `margin` from the
            world. With margin 0 a check is one FCL collide of the two BVHs, as OMPL.app's FCLStateValidityChecker.
            Mesh-vs-mesh checks surfaces: a robot entirely inside a closed obstacle is not detected (as in OMPL.app).
            Stateless and thread-safe. */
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

            /** \brief The robot's pose at a state (planar states at z = 0, rotated about z). */
            fcl::Transform3d pose(const ompl::base::State *state) const;

            /** \brief Whether the robot at the pose (position, rotation) touches the world (the true geometry: no
                margin, bounds not checked). */
            bool collides(const fcl::Transform3d &pose) const;

            /** \brief Whether the robot touches the world while moving from pose `a` to pose `b`: FCL's continuous
                collision check by conservative advancement along the screw motion between the poses, as OMPL.app's
                continuous motion validator. A screw motion is OMPL's interpolation for translations; for motions
                that also rotate it is another path between the same poses. `contactTime` (if given) receives a
                fraction of the motion at or before the first contact. */
            bool collidesAlong(const fcl::Transform3d &a, const fcl::Transform3d &b,
                               double *contactTime = nullptr) const;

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
            bool planar_;
        };

        /** \brief Motions checked by FCL's continuous collision check (MeshCollisionChecker::collidesAlong()) instead
            of at discrete states, as OMPL.app's FCLContinuousMotionValidator. The end state is checked as a state
            (bounds included); the start is assumed valid, as OMPL's motion validators do. */
        class MeshContinuousMotionValidator : public ompl::base::MotionValidator
        {
        public:
            MeshContinuousMotionValidator(const ompl::base::SpaceInformationPtr &si,
                                          std::shared_ptr<const MeshCollisionChecker> checker);

            bool checkMotion(const ompl::base::State *s1, const ompl::base::State *s2) const override;

            /** \brief On contact, `lastValid` receives a valid state before it (stepping back from the contact in
                hundredths of the motion, at worst s1) and its fraction of the motion. */
            bool checkMotion(const ompl::base::State *s1, const ompl::base::State *s2,
                             std::pair<ompl::base::State *, double> &lastValid) const override;

        private:
            std::shared_ptr<const MeshCollisionChecker> checker_;
        };

        /** \brief The pose of an SE(3) state as an FCL transform. */
        fcl::Transform3d poseOf(const ompl::base::State *state);

        /** \brief Builds the problem of a .cfg: SE(3), or the planar space, with the volume as position bounds; the
            mesh collision checker and motion validator of `spec.collisionChecking`; start, goal (within
            `spec.goalThreshold`) and the objective (with its threshold if set); the [problem] context keys applied
            to the space information and the valid-state sampler. Problem::configure applies a planner instance's
            `problem.*` keys. Throws arcnav::Error naming the key for a mesh that cannot be read or a context key or
            value that neither the space information nor the sampler takes, and std::invalid_argument for a start or
            goal in collision or outside the volume. */
        problems::Problem makeMeshProblem(const MeshProblemSpec &spec, const std::string &name);
    } // namespace benchmark
} // namespace arcnav

#endif // ARCNAV_BENCHMARK_MESH_PROBLEM_
