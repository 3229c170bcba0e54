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

#ifndef ARCNAV_WORLD_COLLISION_ENGINE_
#define ARCNAV_WORLD_COLLISION_ENGINE_

#include <memory>
#include <string>

#include <Eigen/Geometry>

#include "arcnav/world/Body.h"
#include "arcnav/world/CollisionMap.h"

namespace arcnav
{
    /** \brief One interface for body-vs-map checks; FclEngine (exact) and DistanceFieldEngine (fast, conservative)
        implement it. Queries are const and thread-safe. */
    class CollisionEngine
    {
    public:
        /** \brief The engine checks \e body against \e map, keeping \e margin (m) of extra distance. */
        CollisionEngine(std::shared_ptr<const CollisionMap> map, Body body, double margin)
            : map_(std::move(map)), body_(std::move(body)), margin_(margin)
        {
        }
        virtual ~CollisionEngine() = default;

        /** \brief True when the body at \e T_world_body keeps at least the margin from every obstacle voxel. */
        virtual bool isFree(const Eigen::Isometry3d &T_world_body) const = 0;

        /** \brief A lower bound on the distance (m) from the body at \e T_world_body to the nearest obstacle voxel;
            0 or less when in collision. The margin is not subtracted. */
        virtual double clearance(const Eigen::Isometry3d &T_world_body) const = 0;

        /** \brief True when clearance() costs about as much as isFree(), so a motion validator may use it to skip
            checks. */
        virtual bool hasCheapClearance() const = 0;

        /** \brief "exact" or "fast". */
        virtual std::string name() const = 0;

        /** \brief The map checked against. */
        const CollisionMap &map() const
        {
            return *map_;
        }

        /** \brief Shared handle on the map. */
        const std::shared_ptr<const CollisionMap> &mapPtr() const
        {
            return map_;
        }

        /** \brief The body checked. */
        const Body &body() const
        {
            return body_;
        }

        /** \brief Extra distance (m) every state keeps from obstacles. */
        double margin() const
        {
            return margin_;
        }

    protected:
        std::shared_ptr<const CollisionMap> map_;
        Body body_;
        double margin_;
    };

    /** \brief Shared pointer to a CollisionEngine. */
    using CollisionEnginePtr = std::shared_ptr<const CollisionEngine>;
} // namespace arcnav

#endif
