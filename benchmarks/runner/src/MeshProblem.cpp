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

#include "arcnav/benchmark/MeshProblem.h"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <map>
#include <set>
#include <limits>
#include <stdexcept>

#include <fcl/narrowphase/collision.h>
#include <fcl/narrowphase/continuous_collision.h>
#include <fcl/narrowphase/distance.h>

#include <ompl/base/DiscreteMotionValidator.h>
#include <ompl/base/ScopedState.h>
#include <ompl/base/goals/GoalState.h>
#include <ompl/base/objectives/MaximizeMinClearanceObjective.h>
#include <ompl/base/objectives/MechanicalWorkOptimizationObjective.h>
#include <ompl/base/objectives/PathLengthOptimizationObjective.h>
#include <ompl/base/samplers/BridgeTestValidStateSampler.h>
#include <ompl/base/samplers/GaussianValidStateSampler.h>
#include <ompl/base/samplers/MaximizeClearanceValidStateSampler.h>
#include <ompl/base/samplers/ObstacleBasedValidStateSampler.h>
#include <ompl/base/samplers/UniformValidStateSampler.h>
#include <ompl/base/spaces/DubinsStateSpace.h>
#include <ompl/base/spaces/ReedsSheppStateSpace.h>
#include <ompl/base/spaces/SE2StateSpace.h>
#include <ompl/base/spaces/SE3StateSpace.h>

#include "arcnav/common/Error.h"

namespace ob = ompl::base;
namespace og = ompl::geometric;

namespace arcnav
{
    namespace benchmark
    {
        namespace
        {
            std::string describePose(const std::array<double, 3> &p, const std::array<double, 4> &a, bool planar)
            {
                if (planar)
                    return "(" + std::to_string(p[0]) + ", " + std::to_string(p[1]) + ") at " + std::to_string(a[3]) +
                           " rad";
                return "(" + std::to_string(p[0]) + ", " + std::to_string(p[1]) + ", " + std::to_string(p[2]) +
                       ") rotated by " + std::to_string(a[3]) + " rad about (" + std::to_string(a[0]) + ", " +
                       std::to_string(a[1]) + ", " + std::to_string(a[2]) + ")";
            }
        } // namespace

        std::shared_ptr<fcl::BVHModel<fcl::OBBRSSd>> makeBVH(const TriangleMesh &mesh)
        {
            auto model = std::make_shared<fcl::BVHModel<fcl::OBBRSSd>>();
            std::vector<fcl::Triangle> triangles;
            triangles.reserve(mesh.triangles.size());
            for (const Eigen::Vector3i &t : mesh.triangles)
                triangles.emplace_back(t[0], t[1], t[2]);
            model->beginModel(static_cast<int>(mesh.triangles.size()), static_cast<int>(mesh.vertices.size()));
            model->addSubModel(mesh.vertices, triangles);
            model->endModel();
            model->computeLocalAABB();
            return model;
        }

        fcl::Vector3d robotOrigin(const TriangleMesh &mesh, bool planar)
        {
            fcl::Vector3d sum = fcl::Vector3d::Zero();
            for (const auto &v : mesh.vertices)
                sum += v;
            fcl::Vector3d origin = sum / static_cast<double>(mesh.vertices.size());
            if (planar)
                origin.z() = 0.0;
            return origin;
        }

        RobotGeometry makeRobotGeometry(const TriangleMesh &mesh, bool planar)
        {
            RobotGeometry robot;
            robot.mesh = mesh.translated(-robotOrigin(mesh, planar));
            for (const auto &v : robot.mesh.vertices)
                robot.radius = std::max(robot.radius, v.norm());
            robot.thinnestExtent = (mesh.upper() - mesh.lower()).minCoeff();
            return robot;
        }

        double motionCheckDisplacement(const RobotGeometry &robot)
        {
            return 0.25 * robot.thinnestExtent;
        }

        double motionCheckStep(const RobotGeometry &robot, double turningRadius)
        {
            if (turningRadius > 0.0)
                return motionCheckDisplacement(robot) / (1.0 + robot.radius / turningRadius);
            return motionCheckDisplacement(robot) / std::max(1.0, 2.0 * robot.radius);
        }

        double collisionMargin(const RobotGeometry &robot)
        {
            return 0.51 * motionCheckDisplacement(robot);
        }

        MeshCollisionChecker::MeshCollisionChecker(const ob::SpaceInformationPtr &si,
                                                   std::shared_ptr<fcl::BVHModel<fcl::OBBRSSd>> robot,
                                                   std::shared_ptr<fcl::BVHModel<fcl::OBBRSSd>> world, double margin)
            : ob::StateValidityChecker(si), robot_(std::move(robot)), world_(std::move(world)), margin_(margin),
              planar_(dynamic_cast<const ob::SE2StateSpace *>(si->getStateSpace().get()) != nullptr)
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

        fcl::Transform3d MeshCollisionChecker::pose(const ob::State *state) const
        {
            if (!planar_)
                return poseOf(state);
            const auto *se2 = state->as<ob::SE2StateSpace::StateType>();
            fcl::Transform3d pose = fcl::Transform3d::Identity();
            pose.translation() = fcl::Vector3d(se2->getX(), se2->getY(), 0.0);
            pose.linear() = Eigen::AngleAxisd(se2->getYaw(), fcl::Vector3d::UnitZ()).toRotationMatrix();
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

        bool MeshCollisionChecker::collidesAlong(const fcl::Transform3d &a, const fcl::Transform3d &b,
                                                 double *contactTime) const
        {
            if (!world_)
                return false;
            // As OMPL.app's continuous validator: conservative advancement (at most 10 steps, time of contact to
            // 1e-4) along the screw motion between the poses. (FCL 0.7's conservative advancement misses contacts
            // along its linear-interpolation motion, and its naive solver only samples 10 poses.)
            const fcl::ContinuousCollisionRequestd request(10, 1e-4, fcl::CCDM_SCREW, fcl::GST_LIBCCD,
                                                           fcl::CCDC_CONSERVATIVE_ADVANCEMENT);
            fcl::ContinuousCollisionResultd result;
            fcl::continuousCollide(robot_.get(), a, b, world_.get(), fcl::Transform3d::Identity(),
                                   fcl::Transform3d::Identity(), request, result);
            if (result.is_collide && contactTime != nullptr)
                *contactTime = result.time_of_contact;
            return result.is_collide;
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
            const fcl::Transform3d p = pose(state);
            // The contact test first (cheaper), then the clearance.
            return !collides(p) && (margin_ <= 0.0 || distance(p) >= margin_);
        }

        double MeshCollisionChecker::clearance(const ob::State *state) const
        {
            return distance(pose(state));
        }

        MeshContinuousMotionValidator::MeshContinuousMotionValidator(
            const ob::SpaceInformationPtr &si, std::shared_ptr<const MeshCollisionChecker> checker)
            : ob::MotionValidator(si), checker_(std::move(checker))
        {
        }

        bool MeshContinuousMotionValidator::checkMotion(const ob::State *s1, const ob::State *s2) const
        {
            const bool valid = si_->isValid(s2) && !checker_->collidesAlong(checker_->pose(s1), checker_->pose(s2));
            valid ? ++valid_ : ++invalid_;
            return valid;
        }

        bool MeshContinuousMotionValidator::checkMotion(const ob::State *s1, const ob::State *s2,
                                                        std::pair<ob::State *, double> &lastValid) const
        {
            double t = 1.0;
            const bool valid = !checker_->collidesAlong(checker_->pose(s1), checker_->pose(s2), &t) && si_->isValid(s2);
            if (!valid)
            {
                ob::State *last = lastValid.first != nullptr ? lastValid.first : si_->allocState();
                t = std::min(t, 1.0);
                do
                {
                    t = std::max(0.0, t - 0.01);
                    si_->getStateSpace()->interpolate(s1, s2, t, last);
                } while (t > 0.0 && !si_->isValid(last));
                if (t == 0.0)
                    si_->copyState(last, s1);
                lastValid.second = t;
                if (lastValid.first == nullptr)
                    si_->freeState(last);
            }
            valid ? ++valid_ : ++invalid_;
            return valid;
        }

        namespace
        {
            ob::ValidStateSamplerPtr makeSampler(const ob::SpaceInformation *si, const std::string &type)
            {
                if (type == "gaussian")
                    return std::make_shared<ob::GaussianValidStateSampler>(si);
                if (type == "obstacle_based")
                    return std::make_shared<ob::ObstacleBasedValidStateSampler>(si);
                if (type == "max_clearance")
                    return std::make_shared<ob::MaximizeClearanceValidStateSampler>(si);
                if (type == "bridge_test")
                    return std::make_shared<ob::BridgeTestValidStateSampler>(si);
                if (type == "uniform")
                    return std::make_shared<ob::UniformValidStateSampler>(si);
                throw std::invalid_argument("unknown sampler '" + type +
                                            "'; expected uniform, gaussian, obstacle_based, max_clearance or "
                                            "bridge_test");
            }

            // ParamSet::setParam, which OMPL 1.5.2 lets throw for a value of the wrong type: false then.
            bool setParam(ob::ParamSet &params, const std::string &key, const std::string &value)
            {
                try
                {
                    return params.setParam(key, value);
                }
                catch (const std::exception &)
                {
                    return false;
                }
            }

            // The [problem] settings of a .cfg (the problem's own, then a planner instance's on top) on the space
            // information: its parameters (and the space's), the valid-state sampler with its parameters, the
            // objective's threshold. Each call starts from the values the problem had when it was built.
            class ContextApplier
            {
            public:
                ContextApplier(const ob::SpaceInformationPtr &si, ob::OptimizationObjectivePtr objective,
                               const MeshProblemSpec &spec)
                    : si_(si), objective_(std::move(objective)), spec_(spec),
                      defaultThreshold_(objective_->getCostThreshold())
                {
                    const ob::StateSpacePtr &space = si_->getStateSpace();
                    segmentFraction_ = space->getLongestValidSegmentFraction();
                    segmentCountFactor_ = space->getValidSegmentCountFactor();
                    si_->params().getParams(siDefaults_);
                    for (const auto &projection : space->getRegisteredProjections())
                        cellSizes_[projection.first] = projection.second->getCellSizes();
                }

                void operator()(const std::map<std::string, std::string> &instance,
                                const std::map<std::string, std::string> &instanceWhere) const
                {
                    // Restore the problem as built (the space's segment settings and the projections' cell sizes
                    // exactly, any other parameter the last call set from its text value).
                    const ob::StateSpacePtr &space = si_->getStateSpace();
                    space->setLongestValidSegmentFraction(segmentFraction_);
                    space->setValidSegmentCountFactor(segmentCountFactor_);
                    for (const auto &key : touched_)
                        if (!siDefaults_[key].empty() && key.rfind("projection.", 0) != 0)
                            si_->params().setParam(key, siDefaults_[key]);
                    touched_.clear();
                    for (const auto &projection : space->getRegisteredProjections())
                        projection.second->setCellSizes(cellSizes_.at(projection.first));
                    // The problem's keys, then the instance's.
                    std::map<std::string, std::string> all = spec_.context;
                    std::map<std::string, std::string> where = spec_.contextWhere;
                    for (const auto &kv : instance)
                    {
                        all[kv.first] = kv.second;
                        const auto at = instanceWhere.find(kv.first);
                        where[kv.first] = at == instanceWhere.end() ? "[planner] problem." + kv.first : at->second;
                    }
                    auto fail = [&where](const std::string &key, const std::string &what)
                    { return Error(where[key], "", what); };

                    std::string sampler = spec_.sampler;
                    double threshold = spec_.objectiveThreshold;
                    std::map<std::string, std::string> samplerParams;
                    const auto probe = [this](const std::string &type) { return makeSampler(si_.get(), type); };
                    for (const auto &kv : all)
                    {
                        if (kv.first == "sampler")
                        {
                            try
                            {
                                probe(kv.second);
                            }
                            catch (const std::invalid_argument &e)
                            {
                                throw fail(kv.first, e.what());
                            }
                            sampler = kv.second;
                        }
                        else if (kv.first == "objective.threshold")
                        {
                            char *end = nullptr;
                            threshold = std::strtod(kv.second.c_str(), &end);
                            if (kv.second.empty() || *end != '\0' || !std::isfinite(threshold))
                                throw fail(kv.first, "expected a number (a cost), got '" + kv.second + "'");
                        }
                    }
                    // Space-information parameters, then the space's setup (which derives the longest valid segment
                    // from its fraction), then the projections' (whose cell sizes that setup may reset).
                    std::vector<std::pair<std::string, std::string>> ordered;
                    for (const auto &kv : all)
                        if (kv.first.rfind("projection.", 0) != 0)
                            ordered.push_back(kv);
                    const std::size_t beforeProjections = ordered.size();
                    for (const auto &kv : all)
                        if (kv.first.rfind("projection.", 0) == 0)
                            ordered.push_back(kv);
                    for (std::size_t i = 0; i < ordered.size(); ++i)
                    {
                        if (i == beforeProjections)
                            space->setup();
                        const auto &kv = ordered[i];
                        if (kv.first == "sampler" || kv.first == "objective.threshold")
                            continue;
                        if (kv.first == "longest_valid_segment_fraction" && spec_.collisionChecking == "conservative")
                            throw fail(kv.first, "collision_checking=conservative derives the motion resolution from "
                                                 "the robot's size; expected no longest_valid_segment_fraction with "
                                                 "it");
                        if (si_->params().hasParam(kv.first))
                        {
                            touched_.insert(kv.first);
                            if (!setParam(si_->params(), kv.first, kv.second))
                                throw fail(kv.first, "the space information refuses '" + kv.second +
                                                         "'; expected a value of the parameter's type and range");
                            continue;
                        }
                        const ob::ValidStateSamplerPtr s = probe(sampler);
                        if (!s->params().hasParam(kv.first))
                        {
                            std::vector<std::string> names;
                            si_->params().getParamNames(names);
                            std::vector<std::string> samplerNames;
                            s->params().getParamNames(samplerNames);
                            names.insert(names.end(), samplerNames.begin(), samplerNames.end());
                            std::string list;
                            for (const auto &n : names)
                                list += (list.empty() ? "" : ", ") + n;
                            throw fail(kv.first, "unknown key; expected a key of OMPL.app's [problem] section, a "
                                                 "parameter of the space information or of the " +
                                                     sampler + " sampler (" + list +
                                                     "), sampler or objective.threshold");
                        }
                        if (!setParam(s->params(), kv.first, kv.second))
                            throw fail(kv.first, "the " + sampler + " sampler refuses '" + kv.second +
                                                     "'; expected a value of the parameter's type and range");
                        samplerParams[kv.first] = kv.second;
                    }
                    if (beforeProjections == ordered.size())
                        space->setup();
                    si_->setValidStateSamplerAllocator(
                        [sampler, samplerParams](const ob::SpaceInformation *si)
                        {
                            ob::ValidStateSamplerPtr s = makeSampler(si, sampler);
                            s->params().setParams(samplerParams);
                            return s;
                        });
                    objective_->setCostThreshold(std::isnan(threshold) ? defaultThreshold_ : ob::Cost(threshold));
                }

            private:
                ob::SpaceInformationPtr si_;
                ob::OptimizationObjectivePtr objective_;
                MeshProblemSpec spec_;
                double segmentFraction_;
                unsigned int segmentCountFactor_;
                mutable std::map<std::string, std::string> siDefaults_;
                mutable std::set<std::string> touched_;
                std::map<std::string, std::vector<double>> cellSizes_;
                ob::Cost defaultThreshold_;
            };
        } // namespace

        problems::Problem makeMeshProblem(const MeshProblemSpec &spec, const std::string &name)
        {
            auto read = [](const std::string &path, const std::string &where, const std::string &what)
            {
                try
                {
                    return loadTriangleMesh(path, MeshImport::OmplApp);
                }
                catch (const Error &e)
                {
                    throw Error(where, "",
                                "cannot use the " + what + " mesh '" + path + "': " + e.expected() +
                                    "; expected a readable mesh file with triangles (STL, OBJ, PLY or DAE)");
                }
            };
            const RobotGeometry robot = makeRobotGeometry(read(spec.robotMesh, spec.robotWhere, "robot"), spec.planar);
            TriangleMesh worldMesh;
            if (!spec.worldMesh.empty())
                worldMesh = read(spec.worldMesh, spec.worldWhere, "world");

            const unsigned int dims = spec.planar ? 2u : 3u;
            ob::RealVectorBounds bounds(dims);
            for (unsigned int i = 0; i < dims; ++i)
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
            ob::StateSpacePtr space;
            double turningRadius = 0.0; // of a car's space
            if (!spec.planar)
            {
                auto se3 = std::make_shared<ob::SE3StateSpace>();
                se3->setBounds(bounds);
                space = se3;
            }
            else
            {
                std::shared_ptr<ob::SE2StateSpace> se2;
                if (spec.stateSpace == "se2")
                    se2 = std::make_shared<ob::SE2StateSpace>();
                else if (spec.stateSpace == "dubins" || spec.stateSpace == "dubinssymmetric")
                    se2 = std::make_shared<ob::DubinsStateSpace>(spec.turningRadius,
                                                                 spec.stateSpace == "dubinssymmetric");
                else if (spec.stateSpace == "reedsshepp")
                    se2 = std::make_shared<ob::ReedsSheppStateSpace>(spec.turningRadius);
                else
                    throw std::invalid_argument("unknown state space '" + spec.stateSpace +
                                                "'; expected se2, dubins, dubinssymmetric or reedsshepp");
                if (spec.stateSpace != "se2")
                    turningRadius = spec.turningRadius;
                se2->setBounds(bounds);
                space = se2;
            }

            problems::Problem p;
            p.name = name;
            p.setup = std::make_shared<og::SimpleSetup>(space);
            const ob::SpaceInformationPtr &si = p.setup->getSpaceInformation();
            std::shared_ptr<fcl::BVHModel<fcl::OBBRSSd>> world;
            if (!worldMesh.vertices.empty())
                world = makeBVH(worldMesh);
            const bool conservative = spec.collisionChecking == "conservative";
            if (!conservative && spec.collisionChecking != "discrete" && spec.collisionChecking != "continuous")
                throw std::invalid_argument("unknown collision checking '" + spec.collisionChecking +
                                            "'; expected discrete, conservative or continuous");
            const auto checker = std::make_shared<MeshCollisionChecker>(si, makeBVH(robot.mesh), world,
                                                                        conservative ? collisionMargin(robot) : 0.0);
            si->setStateValidityChecker(checker);
            if (conservative)
            {
                // The resolution is a fraction of the space's maximum extent; the step is tied to the robot's size.
                si->setStateValidityCheckingResolution(
                    std::min(1.0, motionCheckStep(robot, turningRadius) / space->getMaximumExtent()));
                si->setMotionValidator(std::make_shared<ob::DiscreteMotionValidator>(si));
            }
            else if (spec.collisionChecking == "continuous")
                si->setMotionValidator(std::make_shared<MeshContinuousMotionValidator>(si, checker));
            else
                si->setMotionValidator(std::make_shared<ob::DiscreteMotionValidator>(si));

            ob::OptimizationObjectivePtr objective;
            if (spec.objective == "length")
                objective = std::make_shared<ob::PathLengthOptimizationObjective>(si);
            else if (spec.objective == "max_min_clearance")
                objective = std::make_shared<ob::MaximizeMinClearanceObjective>(si);
            else if (spec.objective == "mechanical_work")
                objective = std::make_shared<ob::MechanicalWorkOptimizationObjective>(si);
            else
                throw std::invalid_argument("unknown objective '" + spec.objective +
                                            "'; expected length, max_min_clearance or mechanical_work");
            p.setup->setOptimizationObjective(objective);

            ob::ScopedState<> s(space);
            ob::ScopedState<> g(space);
            for (auto [state, position, axisAngle] : {std::make_tuple(s.get(), spec.startPosition, spec.startAxisAngle),
                                                      std::make_tuple(g.get(), spec.goalPosition, spec.goalAxisAngle)})
            {
                if (spec.planar)
                {
                    auto *se2 = state->as<ob::SE2StateSpace::StateType>();
                    se2->setXY(position[0], position[1]);
                    se2->setYaw(axisAngle[3]);
                }
                else
                {
                    auto *se3 = state->as<ob::SE3StateSpace::StateType>();
                    se3->setXYZ(position[0], position[1], position[2]);
                    se3->rotation().setAxisAngle(axisAngle[0], axisAngle[1], axisAngle[2], axisAngle[3]);
                }
            }
            p.setup->setStartAndGoalStates(s, g, spec.goalThreshold);
            si->setup(); // not SimpleSetup::setup(), which would also make a default planner

            const auto applier = std::make_shared<ContextApplier>(si, objective, spec);
            (*applier)({}, {}); // the problem's own context keys, checked here
            p.configure = [applier](const std::map<std::string, std::string> &context,
                                    const std::map<std::string, std::string> &where) { (*applier)(context, where); };

            for (const auto &[label, state, position, axisAngle] :
                 {std::make_tuple("start", s.get(), spec.startPosition, spec.startAxisAngle),
                  std::make_tuple("goal", g.get(), spec.goalPosition, spec.goalAxisAngle)})
            {
                const std::string pose = describePose(position, axisAngle, spec.planar);
                if (!si->satisfiesBounds(state))
                    throw std::invalid_argument(std::string("the ") + label + " position is outside the volume");
                if (checker->collides(checker->pose(state)))
                    throw std::invalid_argument(std::string("the ") + label + " pose " + pose +
                                                " is in collision (the pose of the robot mesh's vertex mean, as "
                                                "OMPL.app's)");
                if (!si->isValid(state))
                    throw std::invalid_argument(std::string("the ") + label + " pose " + pose + " is only " +
                                                std::to_string(checker->clearance(state)) +
                                                " from the world; expected at least the margin " +
                                                std::to_string(checker->margin()) +
                                                " that valid states keep (collision_checking=conservative)");
            }
            return p;
        }
    } // namespace benchmark
} // namespace arcnav
