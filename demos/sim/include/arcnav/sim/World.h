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

#ifndef ARCNAV_SIM_WORLD_
#define ARCNAV_SIM_WORLD_

#include "arcnav/common/Box.h"
#include "arcnav/common/Error.h"
#include "arcnav/common/Mesh.h"
#include "arcnav/sim/Person.h"

#include <Eigen/Core>

#include <limits>
#include <stdexcept>
#include <string>
#include <vector>

namespace arcnav
{
    namespace sim
    {
        /** \brief A solid vertical cylinder from zMin to zMin + height. */
        struct Cylinder
        {
            std::string name;                                       ///< for diagnostics
            Eigen::Vector2d center_world = Eigen::Vector2d::Zero(); ///< axis position [m]
            double zMin = 0.0;                                      ///< bottom [m]
            double height = 1.0;                                    ///< [m]
            double radius = 0.5;                                    ///< [m]
        };

        /** \brief A solid given by its closed triangle surface, in the world frame (placed when loaded). Seen by the
            depth camera by its triangles; for clearance() a point whose vertical line inside the height band lies
            inside the surface is inside the solid. */
        struct MeshSolid
        {
            std::string name;                             ///< for diagnostics
            TriangleMesh surface;                         ///< the closed surface, world frame [m]
            Eigen::Vector3d lo = Eigen::Vector3d::Zero(); ///< axis-aligned bounds of the triangles [m]
            Eigen::Vector3d hi = Eigen::Vector3d::Zero(); ///< see lo
            /** \brief Recompute lo and hi from the triangles' corners (infinite and empty without triangles). */
            void updateBounds();
        };

        /** \brief Read a triangle mesh with arcnav::loadTriangleMesh() (vertices as stored), scale its vertices,
            rotate it by \a yaw about z and move it by \a position. Throws arcnav::Error naming \a file (the world)
            and \a field when \a path cannot be read or holds no triangle. */
        MeshSolid loadMesh(const std::string &path, const std::string &name, double scale, double yaw,
                           const Eigen::Vector3d &position, const std::string &file, const std::string &field);

        /** \brief A ray-cast result. */
        struct RayHit
        {
            /** \brief Ray parameter of the hit: the distance in units of the direction's length; infinity on a miss. */
            double t = std::numeric_limits<double>::infinity();
            /** \brief Name of the object hit ("floor" for the ground plane, empty on a miss). */
            std::string object;
            /** \brief True when something was hit. */
            bool hit() const
            {
                return t < std::numeric_limits<double>::infinity();
            }
        };

        /** \brief A world made of boxes, vertical cylinders, meshes, an optional floor plane z = 0 and moving
            people. */
        class World
        {
        public:
            std::string name = "world";         ///< name of the world
            bool floor = true;                  ///< whether the plane z = 0 is solid (seen by the depth camera)
            std::vector<Box> boxes;             ///< static boxes (walls, table tops, legs, ...)
            std::vector<Cylinder> cylinders;    ///< static cylinders (pillars, bins, ...)
            std::vector<MeshSolid> meshes;      ///< static meshes (closed triangle surfaces)
            std::vector<CrossingPerson> people; ///< moving obstacles

            /** \brief First hit of the ray origin + t * direction with t in [tMin, tMax], people placed at \a time. */
            RayHit raycast(const Eigen::Vector3d &origin_world, const Eigen::Vector3d &direction_world, double tMin,
                           double tMax, double time = 0.0) const;

            /** \brief Like raycast, without the object's name: the ray parameter of the first hit, infinity on a
                miss (the depth camera's inner loop). */
            double raycastDistance(const Eigen::Vector3d &origin_world, const Eigen::Vector3d &direction_world,
                                   double tMin, double tMax, double time = 0.0) const;

            /** \brief Horizontal distance [m] from (x, y) to the nearest obstacle whose vertical extent overlaps
                [zMin, zMax] (0 inside one); the floor does not count. People are placed at \a time. */
            double clearance(double x, double y, double zMin, double zMax, double time = 0.0) const;

            /** \brief True when a vertical cylinder body (radius, from zMin to zMax) at (x, y) overlaps an obstacle. */
            bool collides(double x, double y, double radius, double zMin, double zMax, double time = 0.0) const
            {
                return clearance(x, y, zMin, zMax, time) < radius;
            }

            /** \brief Axis-aligned bounds of the static objects: (xmin, ymin, zmin) and (xmax, ymax, zmax). */
            std::pair<Eigen::Vector3d, Eigen::Vector3d> bounds() const;
        };

        /** \brief Loads a world from YAML (see doc/stack.md for the format). Throws arcnav::Error. */
        World loadWorld(const std::string &path);
        /** \brief Parses YAML world text; \a sourceName appears in error messages. Throws arcnav::Error. */
        World parseWorld(const std::string &yamlText, const std::string &sourceName = "<string>");

        /** \brief The YAML text of a built-in world ("lab" or "corridor"); throws arcnav::Error for other names. */
        std::string builtinWorldYaml(const std::string &name);
        /** \brief A built-in world ("lab" or "corridor"). */
        World builtinWorld(const std::string &name);
        /** \brief Names of the built-in worlds. */
        std::vector<std::string> builtinWorldNames();
        /** \brief A built-in world by name ("lab", "corridor"), else the world YAML file at \a nameOrPath. Throws
            arcnav::Error naming the file and field (a missing file included). */
        World namedWorld(const std::string &nameOrPath);

        /** \brief Geometry of the built-in lab that tests and demos rely on. */
        struct LabDimensions
        {
            static constexpr double ROOM_X = 10.0;        ///< room length along x [m] (inside, from x = 0)
            static constexpr double ROOM_Y = 8.0;         ///< room width along y [m] (inside, from y = 0)
            static constexpr double WALL_HEIGHT = 2.5;    ///< [m]
            static constexpr double TABLE_HEIGHT = 0.75;  ///< top of the tables [m]
            static constexpr double CHAIR_SEAT = 0.45;    ///< top of the chair seats [m]
            static constexpr double SENSOR_HEIGHT = 0.25; ///< depth sensor mounting height [m]
            static constexpr double ROBOT_HEIGHT = 1.0;   ///< robot top [m]
        };
    } // namespace sim
} // namespace arcnav

#endif
