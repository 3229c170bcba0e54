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

#include "arcnav/common/Error.h"
#include "arcnav/common/Yaml.h"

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
            /** The list of \e size numbers at \e key as a vector (\e fallback when absent and not \e required). */
            Eigen::VectorXd vector(YamlFields &f, const std::string &key, int size, bool required,
                                   const Eigen::VectorXd &fallback, const Range &range = Range::finite())
            {
                const std::vector<double> v = f.numbers(key, static_cast<std::size_t>(size), required, range);
                return v.empty() ? fallback : Eigen::Map<const Eigen::VectorXd>(v.data(), size);
            }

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
                YamlFields f(node, file, path);
                const std::string type = f.string("type", "");
                const std::string name = f.string("name", path);
                const double yaw = f.number("yaw", 0.0, Range::finite());
                if (type == "box")
                {
                    Box b;
                    b.name = name;
                    b.center_world = vector(f, "center", 3, true, Eigen::Vector3d::Zero());
                    b.size = vector(f, "size", 3, true, Eigen::Vector3d::Ones(), Range::positive());
                    b.yaw = yaw;
                    world.boxes.push_back(b);
                    f.rejectUnread("of a box");
                }
                else if (type == "cylinder")
                {
                    Cylinder c;
                    c.name = name;
                    c.center_world = vector(f, "center", 2, true, Eigen::Vector2d::Zero());
                    c.zMin = f.number("z_min", 0.0, Range::finite());
                    c.radius = f.requiredNumber("radius", Range::positive());
                    c.height = f.requiredNumber("height", Range::positive());
                    world.cylinders.push_back(c);
                    f.rejectUnread("of a cylinder");
                }
                else if (type == "table")
                {
                    const Eigen::Vector2d center = vector(f, "center", 2, true, Eigen::Vector2d::Zero());
                    const Eigen::Vector2d size = vector(f, "size", 2, true, Eigen::Vector2d::Ones(), Range::positive());
                    const double height = f.number("height", 0.75, Range::positive());
                    const double thickness = f.number("top_thickness", 0.04, Range::positive());
                    const double leg = f.number("leg_size", 0.05, Range::positive());
                    if (thickness >= height)
                        f.fail(f.get("top_thickness"), "top_thickness", "expected less than height");
                    addBox(world, name + ".top", center, height - thickness, height, size.x(), size.y(), yaw);
                    addLegs(world, name, center, yaw, size.x(), size.y(), leg, height - thickness);
                    f.rejectUnread("of a table");
                }
                else if (type == "chair")
                {
                    // The chair faces +x of its own frame (yaw); the back is at its -x edge.
                    const Eigen::Vector2d center = vector(f, "center", 2, true, Eigen::Vector2d::Zero());
                    const double seat = f.number("seat_size", 0.45, Range::positive());
                    const double seatHeight = f.number("seat_height", 0.45, Range::positive());
                    const double thickness = f.number("seat_thickness", 0.04, Range::positive());
                    const double backHeight = f.number("back_height", 0.9, Range::positive());
                    const double leg = f.number("leg_size", 0.04, Range::positive());
                    if (backHeight <= seatHeight)
                        f.fail(f.get("back_height"), "back_height", "expected more than seat_height");
                    addBox(world, name + ".seat", center, seatHeight - thickness, seatHeight, seat, seat, yaw);
                    addBox(world, name + ".back", center + rotate(yaw, Eigen::Vector2d(-0.5 * (seat - thickness), 0.0)),
                           seatHeight, backHeight, thickness, seat, yaw);
                    addLegs(world, name, center, yaw, seat, seat, leg, seatHeight - thickness);
                    f.rejectUnread("of a chair");
                }
                else if (type == "room")
                {
                    // Four walls around the free rectangle [min, max].
                    const Eigen::Vector2d lo = vector(f, "min", 2, true, Eigen::Vector2d::Zero());
                    const Eigen::Vector2d hi = vector(f, "max", 2, true, Eigen::Vector2d::Ones());
                    const double height = f.number("height", 2.5, Range::positive());
                    const double t = f.number("thickness", 0.1, Range::positive());
                    if (!(hi.x() > lo.x() && hi.y() > lo.y()))
                        f.fail(f.get("max"), "max", "expected greater than min in x and y");
                    const double sx = hi.x() - lo.x() + 2 * t, mx = 0.5 * (lo.x() + hi.x());
                    const double sy = hi.y() - lo.y(), my = 0.5 * (lo.y() + hi.y());
                    addBox(world, name + ".south", {mx, lo.y() - 0.5 * t}, 0.0, height, sx, t, 0.0);
                    addBox(world, name + ".north", {mx, hi.y() + 0.5 * t}, 0.0, height, sx, t, 0.0);
                    addBox(world, name + ".west", {lo.x() - 0.5 * t, my}, 0.0, height, t, sy, 0.0);
                    addBox(world, name + ".east", {hi.x() + 0.5 * t, my}, 0.0, height, t, sy, 0.0);
                    f.rejectUnread("of a room");
                }
                else if (type == "mesh")
                {
                    // A relative path is relative to the world file's folder (to the working directory for YAML
                    // text that is not a file).
                    const std::string meshFile = f.string("file", "");
                    if (meshFile.empty())
                        f.fail(f.get("file"), "file", "expected the path of a mesh file", "nothing");
                    std::filesystem::path meshPath(meshFile);
                    if (meshPath.is_relative() && std::filesystem::exists(file))
                        meshPath = std::filesystem::path(file).parent_path() / meshPath;
                    const Eigen::Vector3d position = vector(f, "position", 3, false, Eigen::Vector3d::Zero());
                    const double scale = f.number("scale", 1.0, Range::positive());
                    world.meshes.push_back(
                        loadMesh(meshPath.string(), name, scale, yaw, position, file, f.field("file")));
                    f.rejectUnread("of a mesh");
                }
                else
                    f.fail(f.get("type"), "type", "expected box, cylinder, table, chair, room or mesh",
                           "'" + type + "'");
            }

            CrossingPerson parsePerson(const YAML::Node &node, const std::string &file, const std::string &path)
            {
                YamlFields f(node, file, path);
                CrossingPerson p;
                p.name = f.string("name", path);
                const YAML::Node route = f.get("route");
                if (route)
                {
                    // A walker: its route's points, each a list of two numbers.
                    if (!route.IsSequence() || route.size() < 2)
                        f.fail(route, "route", "expected a list of at least 2 points [x, y]", describe(route));
                    for (std::size_t i = 0; i < route.size(); ++i)
                    {
                        const std::string name = "route[" + std::to_string(i) + "]";
                        if (!route[i].IsSequence() || route[i].size() != 2)
                            f.fail(route[i], "route", name + ": expected a point [x, y]", describe(route[i]));
                        p.route.emplace_back(f.toNumber(route[i][0], name + "[0]", Range::finite()),
                                             f.toNumber(route[i][1], name + "[1]", Range::finite()));
                    }
                    p.start_world = p.route.front();
                    p.end_world = p.route.back();
                }
                else
                {
                    p.start_world = vector(f, "start", 2, true, Eigen::Vector2d::Zero());
                    p.end_world = vector(f, "end", 2, true, Eigen::Vector2d::Zero());
                }
                p.pauses = f.numbers("pauses", 0, false, Range::atLeast(0.0));
                p.speed = f.number("speed", p.speed, Range::positive());
                p.startTime = f.number("start_time", p.startTime, Range::finite());
                p.pingPong = f.boolean("ping_pong", p.pingPong);
                p.radius = f.number("radius", p.radius, Range::positive());
                p.height = f.number("height", p.height, Range::positive());
                p.stopAtFraction = f.number("stop_at", p.stopAtFraction);
                if (p.stopAtFraction > 1.0)
                    f.fail(f.get("stop_at"), "stop_at", "expected a fraction of the segment in [0, 1] (or < 0: never)",
                           std::to_string(p.stopAtFraction));
                p.stopDuration = f.number("stop_duration", p.stopDuration, Range::atLeast(0.0));
                f.rejectUnread("of a person");
                return p;
            }
        } // namespace

        namespace
        {
            World worldFromYaml(const YAML::Node &root, const std::string &file)
            {
                YamlFields f(root, file, "", "a map with name, floor, objects, people");
                World world;
                world.name = f.string("name", "world");
                world.floor = f.boolean("floor", true);
                const YAML::Node objects = f.get("objects");
                if (objects && !objects.IsSequence())
                    f.fail(objects, "objects", "expected a list of objects", describe(objects));
                for (std::size_t i = 0; objects && i < objects.size(); ++i)
                    parseObject(objects[i], file, "objects[" + std::to_string(i) + "]", world);
                const YAML::Node people = f.get("people");
                if (people && !people.IsSequence())
                    f.fail(people, "people", "expected a list of people", describe(people));
                for (std::size_t i = 0; people && i < people.size(); ++i)
                    world.people.push_back(parsePerson(people[i], file, "people[" + std::to_string(i) + "]"));
                f.rejectUnread("of a world");
                return world;
            }
        } // namespace

        World parseWorld(const std::string &yamlText, const std::string &file)
        {
            return worldFromYaml(parseYaml(yamlText, file), file);
        }

        World loadWorld(const std::string &path)
        {
            return worldFromYaml(loadYamlFile(path), path);
        }
    } // namespace sim
} // namespace arcnav
