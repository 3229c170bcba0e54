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

#include "arcnav/world/FclEngine.h"

#include <limits>

#include <fcl/fcl.h>

namespace arcnav
{
    FclEngine::FclEngine(std::shared_ptr<const CollisionMap> map, Body body, double margin)
        : CollisionEngine(std::move(map), std::move(body), margin)
    {
        auto octree = std::make_shared<fcl::OcTree<double>>(map_->tree());
        // The classified tree stores +2 / -2 log-odds; FCL's default thresholds (occupied >= 0.5, free <= 0.5 in
        // log-odds 0) split them without ambiguity.
        tree_ = std::make_shared<fcl::CollisionObjectd>(octree, Eigen::Isometry3d::Identity());
        tree_->computeAABB();

        switch (body_.kind())
        {
            case Body::Kind::Point:
                parts_.emplace_back(std::make_shared<fcl::Sphered>(1e-6 + margin_), Eigen::Isometry3d::Identity());
                break;
            case Body::Kind::Sphere:
            case Body::Kind::SphereSet:
                for (const auto &s : body_.spheres())
                {
                    Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
                    T.translation() = s.centre;
                    parts_.emplace_back(std::make_shared<fcl::Sphered>(std::max(s.radius, 1e-6) + margin_), T);
                }
                break;
            case Body::Kind::Box:
            {
                Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
                T.translation() = body_.boxCentre();
                const Eigen::Vector3d size = body_.boxSize() + Eigen::Vector3d::Constant(2 * margin_);
                parts_.emplace_back(std::make_shared<fcl::Boxd>(size), T);
                break;
            }
            case Body::Kind::Mesh:
            {
                auto model = std::make_shared<fcl::BVHModel<fcl::OBBRSSd>>();
                const auto &mesh = body_.triangleMesh();
                std::vector<fcl::Triangle> triangles;
                for (const auto &t : mesh.triangles)
                    triangles.emplace_back(t[0], t[1], t[2]);
                model->beginModel();
                model->addSubModel(mesh.vertices, triangles);
                model->endModel();
                parts_.emplace_back(model, Eigen::Isometry3d::Identity());
                break;
            }
        }
    }

    FclEngine::~FclEngine() = default;

    bool FclEngine::isFree(const Eigen::Isometry3d &T_world_body) const
    {
        for (const auto &part : parts_)
        {
            // A fresh collision object per query keeps queries thread-safe (the geometry is shared, read-only).
            fcl::CollisionObjectd object(part.first, T_world_body * part.second);
            fcl::CollisionRequestd request;
            fcl::CollisionResultd result;
            fcl::collide(tree_.get(), &object, request, result);
            if (result.isCollision())
                return false;
        }
        return true;
    }

    double FclEngine::clearance(const Eigen::Isometry3d &T_world_body) const
    {
        if (!isFree(T_world_body))
            return 0.0;
        double best = std::numeric_limits<double>::infinity();
        for (const auto &part : parts_)
        {
            fcl::CollisionObjectd object(part.first, T_world_body * part.second);
            fcl::DistanceRequestd request;
            fcl::DistanceResultd result;
            fcl::distance(tree_.get(), &object, request, result);
            // The parts are inflated by the margin; clearance() reports the distance of the body itself.
            const double inflation = body_.kind() == Body::Kind::Mesh ? 0.0 : margin_;
            best = std::min(best, result.min_distance + inflation);
        }
        return best;
    }
} // namespace arcnav
