#include "arcnav/benchmark/MeshProblem.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

#include <assimp/Importer.hpp>
#include <assimp/postprocess.h>
#include <assimp/scene.h>

#include <fcl/narrowphase/collision.h>
#include <fcl/narrowphase/distance.h>

#include <ompl/base/DiscreteMotionValidator.h>
#include <ompl/base/ScopedState.h>
#include <ompl/base/goals/GoalState.h>
#include <ompl/base/objectives/PathLengthOptimizationObjective.h>
#include <ompl/base/samplers/GaussianValidStateSampler.h>
#include <ompl/base/samplers/MaximizeClearanceValidStateSampler.h>
#include <ompl/base/samplers/ObstacleBasedValidStateSampler.h>
#include <ompl/base/samplers/UniformValidStateSampler.h>
#include <ompl/base/spaces/SE3StateSpace.h>

namespace ob = ompl::base;
namespace og = ompl::geometric;

namespace arcnav
{
    namespace benchmark
    {
        namespace
        {
            // Appends the triangles of `node` and its children, in the frame of the scene's root.
            void collect(const aiScene *scene, const aiNode *node, const aiMatrix4x4 &parent, TriangleMesh &out)
            {
                const aiMatrix4x4 transform = parent * node->mTransformation;
                for (unsigned int m = 0; m < node->mNumMeshes; ++m)
                {
                    const aiMesh *mesh = scene->mMeshes[node->mMeshes[m]];
                    const std::size_t base = out.vertices.size();
                    for (unsigned int v = 0; v < mesh->mNumVertices; ++v)
                    {
                        const aiVector3D p = transform * mesh->mVertices[v];
                        out.vertices.emplace_back(p.x, p.y, p.z);
                    }
                    for (unsigned int f = 0; f < mesh->mNumFaces; ++f)
                    {
                        const aiFace &face = mesh->mFaces[f];
                        if (face.mNumIndices != 3u) // points and lines (aiProcess_Triangulate leaves only these)
                            continue;
                        out.triangles.emplace_back(base + face.mIndices[0], base + face.mIndices[1],
                                                   base + face.mIndices[2]);
                    }
                }
                for (unsigned int c = 0; c < node->mNumChildren; ++c)
                    collect(scene, node->mChildren[c], transform, out);
            }

            ob::State *poseState(const ob::StateSpacePtr &space, const std::array<double, 3> &position,
                                 const std::array<double, 4> &axisAngle)
            {
                ob::State *state = space->allocState();
                auto *se3 = state->as<ob::SE3StateSpace::StateType>();
                se3->setXYZ(position[0], position[1], position[2]);
                se3->rotation().setAxisAngle(axisAngle[0], axisAngle[1], axisAngle[2], axisAngle[3]);
                return state;
            }

            std::string describePose(const std::array<double, 3> &p, const std::array<double, 4> &a)
            {
                return "(" + std::to_string(p[0]) + ", " + std::to_string(p[1]) + ", " + std::to_string(p[2]) +
                       ") rotated by " + std::to_string(a[3]) + " rad about (" + std::to_string(a[0]) + ", " +
                       std::to_string(a[1]) + ", " + std::to_string(a[2]) + ")";
            }
        } // namespace

        fcl::Vector3d TriangleMesh::lower() const
        {
            fcl::Vector3d lo = vertices.front();
            for (const auto &v : vertices)
                lo = lo.cwiseMin(v);
            return lo;
        }

        fcl::Vector3d TriangleMesh::upper() const
        {
            fcl::Vector3d hi = vertices.front();
            for (const auto &v : vertices)
                hi = hi.cwiseMax(v);
            return hi;
        }

        TriangleMesh TriangleMesh::translated(const fcl::Vector3d &offset) const
        {
            TriangleMesh out = *this;
            for (auto &v : out.vertices)
                v += offset;
            return out;
        }

        TriangleMesh loadTriangleMesh(const std::string &path)
        {
            Assimp::Importer importer;
            const aiScene *scene = importer.ReadFile(path, aiProcess_Triangulate | aiProcess_JoinIdenticalVertices |
                                                               aiProcess_SortByPType);
            if (scene == nullptr || scene->mRootNode == nullptr)
                throw std::runtime_error("assimp cannot read it: " + std::string(importer.GetErrorString()));
            TriangleMesh mesh;
            collect(scene, scene->mRootNode, aiMatrix4x4(), mesh);
            if (mesh.triangles.empty())
                throw std::runtime_error("it holds no triangles (" + std::to_string(scene->mNumMeshes) + " meshes, " +
                                         std::to_string(mesh.vertices.size()) + " vertices)");
            for (const auto &v : mesh.vertices)
                if (!v.allFinite())
                    throw std::runtime_error("it has a vertex with a non-finite coordinate");
            return mesh;
        }

        std::shared_ptr<fcl::BVHModel<fcl::OBBRSSd>> makeBVH(const TriangleMesh &mesh)
        {
            auto model = std::make_shared<fcl::BVHModel<fcl::OBBRSSd>>();
            model->beginModel(static_cast<int>(mesh.triangles.size()), static_cast<int>(mesh.vertices.size()));
            model->addSubModel(mesh.vertices, mesh.triangles);
            model->endModel();
            model->computeLocalAABB();
            return model;
        }

        RobotGeometry makeRobotGeometry(const TriangleMesh &mesh)
        {
            RobotGeometry robot;
            const fcl::Vector3d lo = mesh.lower();
            const fcl::Vector3d hi = mesh.upper();
            robot.mesh = mesh.translated(-0.5 * (lo + hi));
            for (const auto &v : robot.mesh.vertices)
                robot.radius = std::max(robot.radius, v.norm());
            robot.thinnestExtent = (hi - lo).minCoeff();
            return robot;
        }

        double motionCheckDisplacement(const RobotGeometry &robot)
        {
            return 0.25 * robot.thinnestExtent;
        }

        double motionCheckStep(const RobotGeometry &robot)
        {
            return motionCheckDisplacement(robot) / std::max(1.0, 2.0 * robot.radius);
        }

        double collisionMargin(const RobotGeometry &robot)
        {
            return 0.51 * motionCheckDisplacement(robot);
        }

        MeshCollisionChecker::MeshCollisionChecker(const ob::SpaceInformationPtr &si,
                                                   std::shared_ptr<fcl::BVHModel<fcl::OBBRSSd>> robot,
                                                   std::shared_ptr<fcl::BVHModel<fcl::OBBRSSd>> world, double margin)
            : ob::StateValidityChecker(si), robot_(std::move(robot)), world_(std::move(world)), margin_(margin)
        {
            specs_.clearanceComputationType = ob::StateValidityCheckerSpecs::EXACT;
        }

        fcl::Transform3d poseOf(const ob::State *state)
        {
            const auto *se3 = state->as<ob::SE3StateSpace::StateType>();
            const auto &q = se3->rotation();
            fcl::Transform3d pose = fcl::Transform3d::Identity();
            pose.translation() = fcl::Vector3d(se3->getX(), se3->getY(), se3->getZ());
            pose.linear() = fcl::Quaterniond(q.w, q.x, q.y, q.z).normalized().toRotationMatrix();
            return pose;
        }

        bool MeshCollisionChecker::collides(const fcl::Transform3d &pose) const
        {
            if (!world_)
                return false;
            fcl::CollisionRequestd request; // one contact is enough, no contact details
            fcl::CollisionResultd result;
            fcl::collide(robot_.get(), pose, world_.get(), fcl::Transform3d::Identity(), request, result);
            return result.isCollision();
        }

        double MeshCollisionChecker::distance(const fcl::Transform3d &pose) const
        {
            if (!world_)
                return std::numeric_limits<double>::infinity();
            fcl::DistanceRequestd request;
            fcl::DistanceResultd result;
            const double d =
                fcl::distance(robot_.get(), pose, world_.get(), fcl::Transform3d::Identity(), request, result);
            return std::max(0.0, d);
        }

        bool MeshCollisionChecker::isValid(const ob::State *state) const
        {
            if (!si_->satisfiesBounds(state))
                return false;
            const fcl::Transform3d pose = poseOf(state);
            // The contact test first (cheaper), then the clearance.
            return !collides(pose) && (margin_ <= 0.0 || distance(pose) >= margin_);
        }

        double MeshCollisionChecker::clearance(const ob::State *state) const
        {
            return distance(poseOf(state));
        }

        problems::Problem makeMeshProblem(const MeshProblemSpec &spec, const std::string &name)
        {
            auto read = [](const std::string &path, const std::string &where, const std::string &what)
            {
                try
                {
                    return loadTriangleMesh(path);
                }
                catch (const std::exception &e)
                {
                    throw ConfigError(where + ": cannot use the " + what + " mesh '" + path + "': " + e.what() +
                                      "; expected a readable mesh file with triangles (STL, OBJ, DAE, PLY, ...)");
                }
            };
            const RobotGeometry robot = makeRobotGeometry(read(spec.robotMesh, spec.robotWhere, "robot"));
            TriangleMesh worldMesh;
            if (!spec.worldMesh.empty())
                worldMesh = read(spec.worldMesh, spec.worldWhere, "world");

            ob::RealVectorBounds bounds(3u);
            for (unsigned int i = 0; i < 3u; ++i)
            {
                if (spec.hasVolume)
                {
                    bounds.setLow(i, spec.volumeMin[i]);
                    bounds.setHigh(i, spec.volumeMax[i]);
                    continue;
                }
                // No volume: the bounding box of the world and of the start and goal positions (OMPL.app's
                // default), grown by the robot's radius when it would be flat.
                double lo = std::min(spec.startPosition[i], spec.goalPosition[i]);
                double hi = std::max(spec.startPosition[i], spec.goalPosition[i]);
                if (!worldMesh.vertices.empty())
                {
                    lo = std::min(lo, worldMesh.lower()[i]);
                    hi = std::max(hi, worldMesh.upper()[i]);
                }
                if (hi - lo < robot.radius)
                {
                    lo -= robot.radius;
                    hi += robot.radius;
                }
                bounds.setLow(i, lo);
                bounds.setHigh(i, hi);
            }
            auto space = std::make_shared<ob::SE3StateSpace>();
            space->setBounds(bounds);

            problems::Problem p;
            p.name = name;
            p.setup = std::make_shared<og::SimpleSetup>(space);
            const ob::SpaceInformationPtr &si = p.setup->getSpaceInformation();
            std::shared_ptr<fcl::BVHModel<fcl::OBBRSSd>> world;
            if (!worldMesh.vertices.empty())
                world = makeBVH(worldMesh);
            const auto checker =
                std::make_shared<MeshCollisionChecker>(si, makeBVH(robot.mesh), world, collisionMargin(robot));
            si->setStateValidityChecker(checker);
            // The resolution is a fraction of the space's maximum extent; the step is tied to the robot's size.
            const double step = motionCheckStep(robot);
            si->setStateValidityCheckingResolution(std::min(1.0, step / space->getMaximumExtent()));
            si->setMotionValidator(std::make_shared<ob::DiscreteMotionValidator>(si));
            if (spec.sampler == "gaussian")
                si->setValidStateSamplerAllocator([](const ob::SpaceInformation *s)
                                                  { return std::make_shared<ob::GaussianValidStateSampler>(s); });
            else if (spec.sampler == "obstacle_based")
                si->setValidStateSamplerAllocator([](const ob::SpaceInformation *s)
                                                  { return std::make_shared<ob::ObstacleBasedValidStateSampler>(s); });
            else if (spec.sampler == "max_clearance")
                si->setValidStateSamplerAllocator(
                    [](const ob::SpaceInformation *s)
                    { return std::make_shared<ob::MaximizeClearanceValidStateSampler>(s); });
            else if (spec.sampler != "uniform")
                throw std::invalid_argument("unknown sampler '" + spec.sampler +
                                            "'; expected uniform, gaussian, obstacle_based or max_clearance");

            auto objective = std::make_shared<ob::PathLengthOptimizationObjective>(si);
            if (!std::isnan(spec.objectiveThreshold))
                objective->setCostThreshold(ob::Cost(spec.objectiveThreshold));
            p.setup->setOptimizationObjective(objective);

            ob::State *start = poseState(space, spec.startPosition, spec.startAxisAngle);
            ob::State *goal = poseState(space, spec.goalPosition, spec.goalAxisAngle);
            ob::ScopedState<> s(space, start);
            ob::ScopedState<> g(space, goal);
            space->freeState(start);
            space->freeState(goal);
            p.setup->setStartAndGoalStates(s, g);
            si->setup(); // not SimpleSetup::setup(), which would also make a default planner
            for (const auto &[label, state, position, axisAngle] :
                 {std::make_tuple("start", s.get(), spec.startPosition, spec.startAxisAngle),
                  std::make_tuple("goal", g.get(), spec.goalPosition, spec.goalAxisAngle)})
            {
                if (!si->satisfiesBounds(state))
                    throw std::invalid_argument(std::string("the ") + label + " position is outside the volume");
                if (checker->collides(poseOf(state)))
                    throw std::invalid_argument(std::string("the ") + label + " pose " +
                                                describePose(position, axisAngle) + " is in collision");
                if (!si->isValid(state))
                    throw std::invalid_argument(
                        std::string("the ") + label + " pose " + describePose(position, axisAngle) + " is only " +
                        std::to_string(checker->clearance(state)) + " from the world; expected at least the margin " +
                        std::to_string(checker->margin()) + " that valid states keep");
            }
            return p;
        }
    } // namespace benchmark
} // namespace arcnav
