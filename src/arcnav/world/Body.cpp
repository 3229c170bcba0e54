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

#include "arcnav/world/Body.h"

#include <cmath>
#include <sstream>

#include "arcnav/common/Error.h"

namespace arcnav
{
    namespace
    {
        double parseNumber(const std::string &text, const std::string &what, const std::string &field)
        {
            try
            {
                std::size_t used = 0;
                double v = std::stod(text, &used);
                if (used != text.size() || !std::isfinite(v))
                    throw std::invalid_argument(text);
                return v;
            }
            catch (const std::exception &)
            {
                throw Error(what, field, "expected a number, got '" + text + "'");
            }
        }

        std::vector<std::string> split(const std::string &text, char sep)
        {
            std::vector<std::string> out;
            std::stringstream ss(text);
            std::string item;
            while (std::getline(ss, item, sep))
                out.push_back(item);
            return out;
        }
    } // namespace

    std::vector<Sphere> coverBoxWithSpheres(const Eigen::Vector3d &min, const Eigen::Vector3d &max, double cell)
    {
        const Eigen::Vector3d size = max - min;
        // Cells along each axis, counted in floating point first: a needle-thin box would need more spheres than
        // memory holds (and more than an int counts).
        Eigen::Vector3d cells;
        for (int i = 0; i < 3; ++i)
            cells[i] = cell > 0.0 ? std::max(1.0, std::ceil(size[i] / cell - 1e-9)) : 1.0;
        const double count = cells.prod();
        if (!(count <= double(maxCoverSpheres)))
            throw Error("body", "box size",
                        "expected a box whose sphere cover needs at most " + std::to_string(maxCoverSpheres) +
                            " spheres (longer edges up to about 100 times the shortest)",
                        "one needing " + std::to_string(count) + " spheres");
        const Eigen::Vector3i n = cells.cast<int>();
        const Eigen::Vector3d step = size.cwiseQuotient(n.cast<double>());
        // The sphere through a cell's corners contains the cell; a hair more guards rounding.
        const double radius = 0.5 * step.norm() * (1.0 + 1e-9) + 1e-12;
        std::vector<Sphere> spheres;
        for (int i = 0; i < n.x(); ++i)
            for (int j = 0; j < n.y(); ++j)
                for (int k = 0; k < n.z(); ++k)
                {
                    Sphere s;
                    s.centre = min + step.cwiseProduct(Eigen::Vector3d(i + 0.5, j + 0.5, k + 0.5));
                    s.radius = radius;
                    spheres.push_back(s);
                }
        return spheres;
    }

    Body Body::point()
    {
        Body b;
        b.kind_ = Kind::Point;
        b.spheres_ = {Sphere{}};
        b.finish();
        return b;
    }

    Body Body::sphere(double radius, const Eigen::Vector3d &centre)
    {
        if (!(radius > 0.0) || !std::isfinite(radius))
            throw Error("body", "sphere radius", "expected a positive number of metres");
        Body b;
        b.kind_ = Kind::Sphere;
        b.spheres_ = {Sphere{centre, radius}};
        b.finish();
        return b;
    }

    Body Body::sphereSet(std::vector<Sphere> spheres)
    {
        if (spheres.empty())
            throw Error("body", "spheres", "expected at least one sphere");
        for (const auto &s : spheres)
            if (!(s.radius >= 0.0) || !std::isfinite(s.radius) || !s.centre.allFinite())
                throw Error("body", "sphere radius", "expected finite centres and radii >= 0 m");
        Body b;
        b.kind_ = Kind::SphereSet;
        b.spheres_ = std::move(spheres);
        b.finish();
        return b;
    }

    Body Body::box(const Eigen::Vector3d &size, const Eigen::Vector3d &centre)
    {
        if (!(size.minCoeff() > 0.0) || !size.allFinite())
            throw Error("body", "box size", "expected three positive edge lengths in metres");
        Body b;
        b.kind_ = Kind::Box;
        b.boxSize_ = size;
        b.boxCentre_ = centre;
        b.spheres_ = coverBoxWithSpheres(centre - 0.5 * size, centre + 0.5 * size, 0.5 * size.minCoeff());
        b.finish();
        return b;
    }

    Body Body::mesh(TriangleMesh mesh)
    {
        if (mesh.triangles.empty() || mesh.vertices.empty())
            throw Error("body", "mesh", "expected at least one triangle");
        for (const auto &t : mesh.triangles)
            for (int i = 0; i < 3; ++i)
                if (t[i] < 0 || t[i] >= static_cast<int>(mesh.vertices.size()))
                    throw Error("body", "mesh triangle index", "expected indices below the vertex count");
        Body b;
        b.kind_ = Kind::Mesh;
        Eigen::AlignedBox3d box;
        for (const auto &v : mesh.vertices)
            box.extend(v);
        b.mesh_ = std::make_shared<const TriangleMesh>(std::move(mesh));
        const Eigen::Vector3d size = box.sizes().cwiseMax(Eigen::Vector3d::Constant(1e-6));
        b.spheres_ =
            coverBoxWithSpheres(box.min(), box.min() + size, std::max(0.5 * size.minCoeff(), size.maxCoeff() / 8));
        b.finish();
        return b;
    }

    Body Body::meshFromFile(const std::string &path, double scale)
    {
        if (!(scale > 0.0) || !std::isfinite(scale))
            throw Error(path, "scale", "expected a positive mesh scale");
        TriangleMesh mesh = loadTriangleMesh(path, MeshImport::Joined);
        for (auto &v : mesh.vertices)
            v *= scale;
        return Body::mesh(std::move(mesh));
    }

    Body Body::parse(const std::string &description, const std::string &what)
    {
        const auto colon = description.find(':');
        const std::string kind = description.substr(0, colon);
        const std::string rest = colon == std::string::npos ? "" : description.substr(colon + 1);
        try
        {
            if (kind == "point" && rest.empty())
                return point();
            if (kind == "sphere")
                return sphere(parseNumber(rest, what, "sphere radius"));
            if (kind == "box")
            {
                const auto parts = split(rest, ',');
                if (parts.size() != 3)
                    throw Error(what, "box", "expected box:SX,SY,SZ (three edge lengths in metres)");
                const Eigen::Vector3d size(parseNumber(parts[0], what, "box size x"),
                                           parseNumber(parts[1], what, "box size y"),
                                           parseNumber(parts[2], what, "box size z"));
                try
                {
                    return box(size);
                }
                catch (const Error &e)
                {
                    throw Error(what, e.field(), e.expected(), e.got());
                }
            }
            if (kind == "spheres")
            {
                std::vector<Sphere> spheres;
                for (const auto &item : split(rest, ';'))
                {
                    const auto p = split(item, ',');
                    if (p.size() != 4)
                        throw Error(what, "spheres", "expected spheres:x,y,z,r;x,y,z,r;... (metres)");
                    spheres.push_back({{parseNumber(p[0], what, "sphere x"), parseNumber(p[1], what, "sphere y"),
                                        parseNumber(p[2], what, "sphere z")},
                                       parseNumber(p[3], what, "sphere radius")});
                }
                return sphereSet(std::move(spheres));
            }
            if (kind == "mesh" && !rest.empty())
            {
                // mesh:PATH or mesh:PATH:SCALE (the last field is a scale when it parses as a number)
                const auto last = rest.rfind(':');
                if (last != std::string::npos)
                {
                    const std::string tail = rest.substr(last + 1);
                    char *end = nullptr;
                    const double s = std::strtod(tail.c_str(), &end);
                    if (!tail.empty() && end != nullptr && *end == '\0')
                        return meshFromFile(rest.substr(0, last), s);
                }
                return meshFromFile(rest);
            }
        }
        catch (const Error &e)
        {
            if (e.input() == "body" && what != "body")
                throw Error(what, e.field(), e.expected(), e.got());
            throw;
        }
        throw Error(what, "kind",
                    "expected point, sphere:R, spheres:x,y,z,r;..., box:SX,SY,SZ or mesh:PATH[:SCALE], got '" +
                        description + "'");
    }

    void Body::finish()
    {
        localBounds_.setEmpty();
        boundingRadius_ = 0.0;
        for (const auto &s : spheres_)
        {
            localBounds_.extend(s.centre - Eigen::Vector3d::Constant(s.radius));
            localBounds_.extend(s.centre + Eigen::Vector3d::Constant(s.radius));
            boundingRadius_ = std::max(boundingRadius_, s.centre.norm() + s.radius);
        }
    }

    std::string Body::describe() const
    {
        std::ostringstream os;
        switch (kind_)
        {
            case Kind::Point:
                os << "point";
                break;
            case Kind::Sphere:
                os << "sphere r=" << spheres_[0].radius << " m";
                break;
            case Kind::SphereSet:
                os << spheres_.size() << " spheres";
                break;
            case Kind::Box:
                os << "box " << boxSize_.x() << " x " << boxSize_.y() << " x " << boxSize_.z() << " m";
                break;
            case Kind::Mesh:
                os << "mesh of " << mesh_->triangles.size() << " triangles";
                break;
        }
        os << " (" << spheres_.size() << " checking spheres, bounding radius " << boundingRadius_ << " m)";
        return os.str();
    }
} // namespace arcnav
