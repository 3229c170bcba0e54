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

#include "arcnav/sim/World.h"

#include <yaml-cpp/yaml.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <set>
#include <sstream>

namespace arcnav
{
    namespace sim
    {
        namespace
        {
            std::string describe(const YAML::Node &node)
            {
                if (!node.IsDefined() || node.IsNull())
                    return "nothing";
                if (node.IsScalar())
                    return "'" + node.Scalar() + "'";
                if (node.IsSequence())
                    return "a list of " + std::to_string(node.size());
                return "a map";
            }

            /** Reads the fields of one YAML map, reporting errors as file: field 'path.key'. */
            class Fields
            {
            public:
                Fields(const YAML::Node &node, std::string file, std::string path)
                    : node_(node), file_(std::move(file)), path_(std::move(path))
                {
                    if (!node_.IsMap())
                        throw WorldError(file_, path_, "a map", describe(node_));
                }

                std::string field(const std::string &key) const
                {
                    return path_.empty() ? key : path_ + "." + key;
                }

                double number(const std::string &key, double fallback, bool required = false, double min = -INFINITY,
                              bool strictlyAbove = false)
                {
                    seen_.insert(key);
                    const YAML::Node n = node_[key];
                    if (!n.IsDefined())
                    {
                        if (required)
                            throw WorldError(file_, field(key), expectation(min, strictlyAbove), "nothing");
                        return fallback;
                    }
                    return check(n, field(key), min, strictlyAbove);
                }

                Eigen::VectorXd vector(const std::string &key, int size, bool required, const Eigen::VectorXd &fallback,
                                       double min = -INFINITY, bool strictlyAbove = false)
                {
                    seen_.insert(key);
                    const YAML::Node n = node_[key];
                    const std::string expected = "a list of " + std::to_string(size) + " numbers";
                    if (!n.IsDefined())
                    {
                        if (required)
                            throw WorldError(file_, field(key), expected, "nothing");
                        return fallback;
                    }
                    if (!n.IsSequence() || static_cast<int>(n.size()) != size)
                        throw WorldError(file_, field(key), expected, describe(n));
                    Eigen::VectorXd v(size);
                    for (int i = 0; i < size; ++i)
                        v(i) = check(n[i], field(key) + "[" + std::to_string(i) + "]", min, strictlyAbove);
                    return v;
                }

                bool boolean(const std::string &key, bool fallback)
                {
                    seen_.insert(key);
                    const YAML::Node n = node_[key];
                    if (!n.IsDefined())
                        return fallback;
                    bool value = false;
                    if (!n.IsScalar() || !YAML::convert<bool>::decode(n, value))
                        throw WorldError(file_, field(key), "true or false", describe(n));
                    return value;
                }

                std::string string(const std::string &key, const std::string &fallback)
                {
                    seen_.insert(key);
                    const YAML::Node n = node_[key];
                    if (!n.IsDefined())
                        return fallback;
                    if (!n.IsScalar())
                        throw WorldError(file_, field(key), "a string", describe(n));
                    return n.Scalar();
                }

                void mark(const std::string &key)
                {
                    seen_.insert(key);
                }

                /** Unknown keys are errors: they are usually typos. */
                void finish(const std::string &what) const
                {
                    for (const auto &item : node_)
                    {
                        const std::string key = item.first.as<std::string>();
                        if (!seen_.count(key))
                            throw WorldError(file_, field(key), "a known key of " + what, "unknown key");
                    }
                }

            private:
                static std::string expectation(double min, bool strictlyAbove)
                {
                    if (std::isinf(min))
                        return "a number";
                    std::ostringstream s;
                    s << "a number " << (strictlyAbove ? "> " : ">= ") << min;
                    return s.str();
                }

                double check(const YAML::Node &n, const std::string &name, double min, bool strictlyAbove) const
                {
                    double value = 0.0;
                    if (n.IsScalar() && (n.Scalar() == "inf" || n.Scalar() == ".inf"))
                        value = INFINITY;
                    else if (!n.IsScalar() || !YAML::convert<double>::decode(n, value) || std::isnan(value))
                        throw WorldError(file_, name, expectation(min, strictlyAbove), describe(n));
                    if (value < min || (strictlyAbove && value <= min))
                        throw WorldError(file_, name, expectation(min, strictlyAbove), describe(n));
                    return value;
                }

                YAML::Node node_;
                std::string file_;
                std::string path_;
                std::set<std::string> seen_;
            };

            Eigen::Vector2d rotate(double yaw, const Eigen::Vector2d &v)
            {
                return Eigen::Vector2d(std::cos(yaw) * v.x() - std::sin(yaw) * v.y(),
                                       std::sin(yaw) * v.x() + std::cos(yaw) * v.y());
            }

            void addBox(World &world, const std::string &name, const Eigen::Vector2d &xy, double zMin, double zMax,
                        double sx, double sy, double yaw)
            {
                Box b;
                b.name = name;
                b.center_world = Eigen::Vector3d(xy.x(), xy.y(), 0.5 * (zMin + zMax));
                b.size = Eigen::Vector3d(sx, sy, zMax - zMin);
                b.yaw = yaw;
                world.boxes.push_back(b);
            }

            void addLegs(World &world, const std::string &name, const Eigen::Vector2d &center, double yaw, double sx,
                         double sy, double leg, double top)
            {
                int k = 0;
                for (int ix : {-1, 1})
                    for (int iy : {-1, 1})
                    {
                        const Eigen::Vector2d offset(ix * 0.5 * (sx - leg), iy * 0.5 * (sy - leg));
                        addBox(world, name + ".leg" + std::to_string(k++), center + rotate(yaw, offset), 0.0, top, leg,
                               leg, yaw);
                    }
            }

            void parseObject(const YAML::Node &node, const std::string &file, const std::string &path, World &world)
            {
                Fields f(node, file, path);
                const std::string type = f.string("type", "");
                const std::string name = f.string("name", path);
                const double yaw = f.number("yaw", 0.0);
                if (type == "box")
                {
                    Box b;
                    b.name = name;
                    b.center_world = f.vector("center", 3, true, Eigen::Vector3d::Zero());
                    b.size = f.vector("size", 3, true, Eigen::Vector3d::Ones(), 0.0, true);
                    b.yaw = yaw;
                    world.boxes.push_back(b);
                    f.finish("a box (type, name, center [x,y,z], size [sx,sy,sz], yaw)");
                }
                else if (type == "cylinder")
                {
                    Cylinder c;
                    c.name = name;
                    c.center_world = f.vector("center", 2, true, Eigen::Vector2d::Zero());
                    c.zMin = f.number("z_min", 0.0);
                    c.radius = f.number("radius", 0.0, true, 0.0, true);
                    c.height = f.number("height", 0.0, true, 0.0, true);
                    world.cylinders.push_back(c);
                    f.finish("a cylinder (type, name, center [x,y], z_min, radius, height)");
                }
                else if (type == "table")
                {
                    const Eigen::Vector2d center = f.vector("center", 2, true, Eigen::Vector2d::Zero());
                    const Eigen::Vector2d size = f.vector("size", 2, true, Eigen::Vector2d::Ones(), 0.0, true);
                    const double height = f.number("height", 0.75, false, 0.0, true);
                    const double thickness = f.number("top_thickness", 0.04, false, 0.0, true);
                    const double leg = f.number("leg_size", 0.05, false, 0.0, true);
                    if (thickness >= height)
                        throw WorldError(file, f.field("top_thickness"), "less than height");
                    addBox(world, name + ".top", center, height - thickness, height, size.x(), size.y(), yaw);
                    addLegs(world, name, center, yaw, size.x(), size.y(), leg, height - thickness);
                    f.finish("a table (type, name, center [x,y], size [sx,sy], height, top_thickness, leg_size, yaw)");
                }
                else if (type == "chair")
                {
                    // The chair faces +x of its own frame (yaw); the back is at its -x edge.
                    const Eigen::Vector2d center = f.vector("center", 2, true, Eigen::Vector2d::Zero());
                    const double seat = f.number("seat_size", 0.45, false, 0.0, true);
                    const double seatHeight = f.number("seat_height", 0.45, false, 0.0, true);
                    const double thickness = f.number("seat_thickness", 0.04, false, 0.0, true);
                    const double backHeight = f.number("back_height", 0.9, false, 0.0, true);
                    const double leg = f.number("leg_size", 0.04, false, 0.0, true);
                    if (backHeight <= seatHeight)
                        throw WorldError(file, f.field("back_height"), "more than seat_height");
                    addBox(world, name + ".seat", center, seatHeight - thickness, seatHeight, seat, seat, yaw);
                    addBox(world, name + ".back", center + rotate(yaw, Eigen::Vector2d(-0.5 * (seat - thickness), 0.0)),
                           seatHeight, backHeight, thickness, seat, yaw);
                    addLegs(world, name, center, yaw, seat, seat, leg, seatHeight - thickness);
                    f.finish("a chair (type, name, center [x,y], yaw, seat_size, seat_height, seat_thickness, "
                             "back_height, leg_size)");
                }
                else if (type == "room")
                {
                    // Four walls around the free rectangle [min, max].
                    const Eigen::Vector2d lo = f.vector("min", 2, true, Eigen::Vector2d::Zero());
                    const Eigen::Vector2d hi = f.vector("max", 2, true, Eigen::Vector2d::Ones());
                    const double height = f.number("height", 2.5, false, 0.0, true);
                    const double t = f.number("thickness", 0.1, false, 0.0, true);
                    if (!(hi.x() > lo.x() && hi.y() > lo.y()))
                        throw WorldError(file, f.field("max"), "greater than min in x and y");
                    const double sx = hi.x() - lo.x() + 2 * t, mx = 0.5 * (lo.x() + hi.x());
                    const double sy = hi.y() - lo.y(), my = 0.5 * (lo.y() + hi.y());
                    addBox(world, name + ".south", {mx, lo.y() - 0.5 * t}, 0.0, height, sx, t, 0.0);
                    addBox(world, name + ".north", {mx, hi.y() + 0.5 * t}, 0.0, height, sx, t, 0.0);
                    addBox(world, name + ".west", {lo.x() - 0.5 * t, my}, 0.0, height, t, sy, 0.0);
                    addBox(world, name + ".east", {hi.x() + 0.5 * t, my}, 0.0, height, t, sy, 0.0);
                    f.finish("a room (type, name, min [x,y], max [x,y], height, thickness)");
                }
                else if (type == "mesh")
                {
                    // A relative path is relative to the world file's folder (to the working directory for YAML
                    // text that is not a file).
                    const std::string meshFile = f.string("file", "");
                    if (meshFile.empty())
                        throw WorldError(file, f.field("file"), "the path of a mesh file", "nothing");
                    std::filesystem::path meshPath(meshFile);
                    if (meshPath.is_relative() && std::filesystem::exists(file))
                        meshPath = std::filesystem::path(file).parent_path() / meshPath;
                    const Eigen::Vector3d position = f.vector("position", 3, false, Eigen::Vector3d::Zero());
                    const double scale = f.number("scale", 1.0, false, 0.0, true);
                    world.meshes.push_back(
                        loadMesh(meshPath.string(), name, scale, yaw, position, file, f.field("file")));
                    f.finish("a mesh (type, name, file, position [x,y,z], yaw, scale)");
                }
                else
                    throw WorldError(file, f.field("type"), "box, cylinder, table, chair, room or mesh",
                                     "'" + type + "'");
            }

            CrossingPerson parsePerson(const YAML::Node &node, const std::string &file, const std::string &path)
            {
                Fields f(node, file, path);
                CrossingPerson p;
                p.name = f.string("name", path);
                p.start_world = f.vector("start", 2, true, Eigen::Vector2d::Zero());
                p.end_world = f.vector("end", 2, true, Eigen::Vector2d::Zero());
                p.speed = f.number("speed", p.speed, false, 0.0, true);
                p.startTime = f.number("start_time", p.startTime);
                p.pingPong = f.boolean("ping_pong", p.pingPong);
                p.radius = f.number("radius", p.radius, false, 0.0, true);
                p.height = f.number("height", p.height, false, 0.0, true);
                p.stopAtFraction = f.number("stop_at", p.stopAtFraction);
                if (p.stopAtFraction > 1.0)
                    throw WorldError(file, f.field("stop_at"), "a fraction of the segment in [0, 1] (or < 0: never)",
                                     std::to_string(p.stopAtFraction));
                p.stopDuration = f.number("stop_duration", p.stopDuration, false, 0.0);
                f.finish("a person (name, start, end, speed, start_time, ping_pong, radius, height, stop_at, "
                         "stop_duration)");
                return p;
            }
        } // namespace

        World parseWorld(const std::string &yamlText, const std::string &file)
        {
            YAML::Node root;
            try
            {
                root = YAML::Load(yamlText);
            }
            catch (const YAML::Exception &e)
            {
                throw WorldError(file, "<syntax>", "valid YAML",
                                 "'" + e.msg + "' at line " + std::to_string(e.mark.line + 1));
            }
            if (!root.IsMap())
                throw WorldError(file, "<root>", "a map with name, floor, objects, people", describe(root));
            Fields f(root, file, "");
            World world;
            world.name = f.string("name", "world");
            world.floor = f.boolean("floor", true);
            const YAML::Node objects = root["objects"];
            if (objects.IsDefined() && !objects.IsSequence())
                throw WorldError(file, "objects", "a list of objects", describe(objects));
            for (std::size_t i = 0; objects.IsDefined() && i < objects.size(); ++i)
                parseObject(objects[i], file, "objects[" + std::to_string(i) + "]", world);
            const YAML::Node people = root["people"];
            if (people.IsDefined() && !people.IsSequence())
                throw WorldError(file, "people", "a list of people", describe(people));
            for (std::size_t i = 0; people.IsDefined() && i < people.size(); ++i)
                world.people.push_back(parsePerson(people[i], file, "people[" + std::to_string(i) + "]"));
            f.mark("objects");
            f.mark("people");
            f.finish("a world (name, floor, objects, people)");
            return world;
        }

        World loadWorld(const std::string &path)
        {
            std::ifstream in(path);
            if (!in)
                throw WorldError(path, "<file>", "a readable YAML world file", "cannot open");
            std::stringstream buffer;
            buffer << in.rdbuf();
            return parseWorld(buffer.str(), path);
        }
    } // namespace sim
} // namespace arcnav
