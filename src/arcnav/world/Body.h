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

#ifndef ARCNAV_WORLD_BODY_
#define ARCNAV_WORLD_BODY_

#include <cstddef>
#include <memory>
#include <string>
#include <vector>

#include <Eigen/Geometry>

#include "arcnav/common/Mesh.h"

namespace arcnav
{
    /** \brief A sphere in the body frame. */
    struct Sphere
    {
        /** \brief Centre in the body frame (m). */
        Eigen::Vector3d centre{Eigen::Vector3d::Zero()};
        /** \brief Radius (m), >= 0. */
        double radius{0.0};
    };

    /** \brief The robot's shape in its body frame: a point, a sphere, a set of spheres, a box or a triangle mesh.
        The pose of the body frame comes from the planning state (see StateSpaces.h).

        Every body also has a sphere set (spheres()): for point, sphere and sphere-set bodies it is the body itself;
        for boxes and meshes it is a conservative cover (every point of the body lies inside some sphere), which is
        what the distance-field engine checks. */
    class Body
    {
    public:
        /** \brief The kinds of body. */
        enum class Kind
        {
            Point,
            Sphere,
            SphereSet,
            Box,
            Mesh
        };

        /** \brief A point at the body origin. */
        static Body point();
        /** \brief One sphere of \e radius (m) centred at \e centre (body frame). Throws arcnav::Error if radius <= 0.
         */
        static Body sphere(double radius, const Eigen::Vector3d &centre = Eigen::Vector3d::Zero());
        /** \brief A union of spheres. Throws arcnav::Error if the set is empty or a radius is negative. */
        static Body sphereSet(std::vector<Sphere> spheres);
        /** \brief An axis-aligned box of edge lengths \e size (m) centred at \e centre (body frame). */
        static Body box(const Eigen::Vector3d &size, const Eigen::Vector3d &centre = Eigen::Vector3d::Zero());
        /** \brief A triangle mesh (body frame, metres after \e scale). */
        static Body mesh(TriangleMesh mesh);
        /** \brief A triangle mesh loaded with loadTriangleMesh() (identical vertices joined), vertices multiplied by
            \e scale. Throws arcnav::Error naming the file if it is missing, unreadable or has no triangles. */
        static Body meshFromFile(const std::string &path, double scale = 1.0);

        /** \brief Parse a body description: "point", "sphere:R", "spheres:x,y,z,r;x,y,z,r;...", "box:SX,SY,SZ",
            "mesh:PATH[:SCALE]". Throws arcnav::Error naming \e what on a bad description. */
        static Body parse(const std::string &description, const std::string &what = "body");

        /** \brief The kind of body. */
        Kind kind() const
        {
            return kind_;
        }

        /** \brief The body as spheres: exact for point/sphere/sphere-set, a conservative cover for box and mesh. */
        const std::vector<Sphere> &spheres() const
        {
            return spheres_;
        }

        /** \brief True when spheres() is the body itself rather than a cover of it. */
        bool spheresAreExact() const
        {
            return kind_ == Kind::Point || kind_ == Kind::Sphere || kind_ == Kind::SphereSet;
        }

        /** \brief Box edge lengths (m); only for Kind::Box. */
        const Eigen::Vector3d &boxSize() const
        {
            return boxSize_;
        }

        /** \brief Box centre in the body frame; only for Kind::Box. */
        const Eigen::Vector3d &boxCentre() const
        {
            return boxCentre_;
        }

        /** \brief The mesh; only for Kind::Mesh. */
        const TriangleMesh &triangleMesh() const
        {
            return *mesh_;
        }

        /** \brief The largest distance (m) of any body point from the body origin: how far a body point can move
            per radian of rotation. */
        double boundingRadius() const
        {
            return boundingRadius_;
        }

        /** \brief Axis-aligned bounds of the body in its own frame. */
        const Eigen::AlignedBox3d &localBounds() const
        {
            return localBounds_;
        }

        /** \brief A short human-readable description ("box 0.5 x 0.4 x 0.3 m"). */
        std::string describe() const;

    private:
        Body() = default;
        void finish();

        Kind kind_{Kind::Point};
        std::vector<Sphere> spheres_;
        Eigen::Vector3d boxSize_{Eigen::Vector3d::Zero()};
        Eigen::Vector3d boxCentre_{Eigen::Vector3d::Zero()};
        std::shared_ptr<const TriangleMesh> mesh_;
        double boundingRadius_{0.0};
        Eigen::AlignedBox3d localBounds_;
    };

    /** \brief At most this many spheres cover a box (coverBoxWithSpheres). */
    constexpr std::size_t maxCoverSpheres = 100000;

    /** \brief Spheres whose union contains the axis-aligned box [\e min, \e max]: the box is cut into near-cubic
        cells no larger than \e cell (m) and each cell gets the sphere through its corners. Throws arcnav::Error
        when that needs more than maxCoverSpheres spheres. */
    std::vector<Sphere> coverBoxWithSpheres(const Eigen::Vector3d &min, const Eigen::Vector3d &max, double cell);
} // namespace arcnav

#endif
