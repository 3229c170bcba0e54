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

#include "arcnav/sim/IndoorWorlds.h"

#include <algorithm>
#include <cmath>
#include <iomanip>
#include <sstream>

namespace arcnav
{
    namespace sim
    {
        namespace
        {
            /** An axis-aligned footprint on the floor: (xmin, ymin) to (xmax, ymax). */
            struct Rect
            {
                double x0, y0, x1, y1;
                Rect inflated(double d) const
                {
                    return {x0 - d, y0 - d, x1 + d, y1 + d};
                }
                bool overlaps(const Rect &o) const
                {
                    return x0 < o.x1 && o.x0 < x1 && y0 < o.y1 && o.y0 < y1;
                }
                bool inside(const Rect &o) const
                {
                    return x0 >= o.x0 && y0 >= o.y0 && x1 <= o.x1 && y1 <= o.y1;
                }
            };

            /** The YAML text of the world and the footprints placed so far. */
            class Builder
            {
            public:
                Builder(std::uint32_t seed, const IndoorWorldOptions &o) : rng_(seed), o_(o)
                {
                    yaml_ << std::fixed << std::setprecision(4) << "name: generated_" << seed << "\nfloor: true\n"
                          << "objects:\n";
                }

                double uniform(double lo, double hi)
                {
                    return std::uniform_real_distribution<double>(lo, hi)(rng_);
                }
                int integer(int lo, int hi)
                {
                    return std::uniform_int_distribution<int>(lo, hi)(rng_);
                }
                std::mt19937 &rng()
                {
                    return rng_;
                }

                /** A box from (x0, y0, z0) to (x1, y1, z1), its corners on whole millimetres (so that the YAML
                    text holds them exactly). */
                void box(const std::string &name, double x0, double y0, double z0, double x1, double y1, double z1)
                {
                    auto mm = [](double v) { return std::round(v * 1000.0) / 1000.0; };
                    x0 = mm(x0), y0 = mm(y0), z0 = mm(z0), x1 = mm(x1), y1 = mm(y1), z1 = mm(z1);
                    yaml_ << "  - {type: box, name: " << name << ", center: [" << 0.5 * (x0 + x1) << ", "
                          << 0.5 * (y0 + y1) << ", " << 0.5 * (z0 + z1) << "], size: [" << x1 - x0 << ", " << y1 - y0
                          << ", " << z1 - z0 << "]}\n";
                }
                void line(const std::string &text)
                {
                    yaml_ << "  - " << text << "\n";
                }
                std::ostringstream &out()
                {
                    return yaml_;
                }

                /** Whether \e r (with the keep-clear margin) is free of the footprints placed and the doorways'
                    approaches, and inside \e room. */
                bool fits(const Rect &r, const Rect &room) const
                {
                    if (!r.inside(room))
                        return false;
                    const Rect grown = r.inflated(o_.keepClear);
                    for (const Rect &f : placed_)
                        if (grown.overlaps(f))
                            return false;
                    for (const Rect &d : doorZones_)
                        if (r.overlaps(d))
                            return false;
                    return true;
                }
                void place(const Rect &r)
                {
                    placed_.push_back(r);
                }
                void keepDoorClear(const Rect &r)
                {
                    doorZones_.push_back(r);
                }

            private:
                std::mt19937 rng_;
                const IndoorWorldOptions &o_;
                std::ostringstream yaml_;
                std::vector<Rect> placed_, doorZones_;
            };

            /** Outer walls around [0, length] x [0, depth] and the walls between rooms, each with a doorway (and a
                lintel above it). */
            void addWalls(Builder &b, const IndoorWorldOptions &o, const std::vector<double> &roomX, double depth,
                          IndoorWorld &out)
            {
                const double t = o.wallThickness, h = o.wallHeight, length = roomX.back();
                b.box("wall_south", -t, -t, 0, length + t, 0, h);
                b.box("wall_north", -t, depth, 0, length + t, depth + t, h);
                b.box("wall_west", -t, 0, 0, 0, depth, h);
                b.box("wall_east", length, 0, 0, length + t, depth, h);
                for (std::size_t i = 1; i + 1 < roomX.size(); i += 2)
                {
                    const double x0 = roomX[i], x1 = roomX[i + 1];
                    const double w = b.uniform(o.minDoorWidth, o.maxDoorWidth);
                    const double y = b.uniform(1.0 + 0.5 * w, depth - 1.0 - 0.5 * w);
                    const std::string n = "wall_" + std::to_string(i / 2);
                    b.box(n + "_a", x0, 0, 0, x1, y - 0.5 * w, h);
                    b.box(n + "_b", x0, y + 0.5 * w, 0, x1, depth, h);
                    b.box(n + "_lintel", x0, y - 0.5 * w, 2.1, x1, y + 0.5 * w, h);
                    out.doorways.emplace_back(0.5 * (x0 + x1), y);
                    b.keepDoorClear({x0 - 1.2, y - 0.5 * w - 0.4, x1 + 1.2, y + 0.5 * w + 0.4});
                }
            }

            /** One piece of furniture of a random kind at a random place in \e room, if it fits. */
            void tryFurniture(Builder &b, const IndoorWorldOptions &o, const Rect &room, const std::string &name)
            {
                const int kind = b.integer(0, 99);
                const bool turned = b.integer(0, 1) == 1;
                auto footprint = [&](double cx, double cy, double sx, double sy)
                {
                    return turned ? Rect{cx - sy / 2, cy - sx / 2, cx + sy / 2, cy + sx / 2}
                                  : Rect{cx - sx / 2, cy - sy / 2, cx + sx / 2, cy + sy / 2};
                };
                const double yaw = turned ? M_PI / 2 : 0.0;
                const double cx = b.uniform(room.x0, room.x1), cy = b.uniform(room.y0, room.y1);
                std::ostringstream s;
                s << std::fixed << std::setprecision(3);
                if (kind < 35) // a desk or a meeting table
                {
                    const bool meeting = kind >= 25;
                    const double sx = meeting ? b.uniform(1.6, 2.6) : b.uniform(1.2, 1.6);
                    const double sy = meeting ? b.uniform(0.9, 1.3) : b.uniform(0.6, 0.8);
                    const Rect r = footprint(cx, cy, sx, sy);
                    if (!b.fits(r, room))
                        return;
                    s << "{type: table, name: " << name << (meeting ? "_table" : "_desk") << ", center: [" << cx << ", "
                      << cy << "], size: [" << sx << ", " << sy << "], height: " << b.uniform(0.72, 0.76)
                      << ", yaw: " << yaw << "}";
                    b.place(r);
                }
                else if (kind < 50) // a chair
                {
                    const Rect r{cx - 0.25, cy - 0.25, cx + 0.25, cy + 0.25};
                    if (!b.fits(r, room))
                        return;
                    s << "{type: chair, name: " << name << "_chair, center: [" << cx << ", " << cy
                      << "], yaw: " << b.integer(0, 3) * M_PI / 2 << "}";
                    b.place(r);
                }
                else if (kind < 80) // against a wall: a cabinet or a shelf board above the robot (an overhang)
                {
                    const bool shelf = kind >= 65;
                    const double length = shelf ? b.uniform(1.0, 2.0) : b.uniform(0.5, 1.0);
                    const double depth = shelf ? b.uniform(0.3, 0.4) : b.uniform(0.4, 0.6);
                    const int side = b.integer(0, 3); // south, north, west, east wall
                    Rect r = side < 2 ? Rect{cx - length / 2, 0, cx + length / 2, depth}
                                      : Rect{0, cy - length / 2, depth, cy + length / 2};
                    if (side == 0)
                        r.y0 = room.y0, r.y1 = room.y0 + depth;
                    else if (side == 1)
                        r.y0 = room.y1 - depth, r.y1 = room.y1;
                    else if (side == 2)
                        r.x0 = room.x0, r.x1 = room.x0 + depth;
                    else
                        r.x0 = room.x1 - depth, r.x1 = room.x1;
                    if (!b.fits(r, room))
                        return;
                    const double z0 = shelf ? b.uniform(1.1, 1.6) : 0.0;
                    const double z1 = shelf ? z0 + 0.03 : b.uniform(1.2, 2.0);
                    b.box(name + (shelf ? "_shelf" : "_cabinet"), r.x0, r.y0, z0, r.x1, r.y1, z1);
                    b.place(r);
                    return;
                }
                else if (kind < 88) // a column
                {
                    const double radius = b.uniform(0.15, 0.3);
                    const Rect r{cx - radius, cy - radius, cx + radius, cy + radius};
                    if (!b.fits(r, room))
                        return;
                    s << "{type: cylinder, name: " << name << "_column, center: [" << cx << ", " << cy
                      << "], radius: " << radius << ", height: " << o.wallHeight << "}";
                    b.place(r);
                }
                else // a crate
                {
                    const double sx = b.uniform(0.4, 0.8), sy = b.uniform(0.4, 0.8);
                    const Rect r = footprint(cx, cy, sx, sy);
                    if (!b.fits(r, room))
                        return;
                    b.box(name + "_crate", r.x0, r.y0, 0.0, r.x1, r.y1, b.uniform(0.3, 0.8));
                    b.place(r);
                    return;
                }
                b.line(s.str());
            }
        } // namespace

        IndoorWorld generateIndoorWorld(std::uint32_t seed, const IndoorWorldOptions &o)
        {
            Builder b(seed, o);
            IndoorWorld out;
            const int rooms = b.integer(std::max(1, o.minRooms), std::max(o.minRooms, o.maxRooms));
            // Whole millimetres, as the YAML text holds them.
            auto mm = [](double v) { return std::round(v * 1000.0) / 1000.0; };
            const double depth = mm(b.uniform(o.minRoomSize, o.maxRoomSize));
            std::vector<double> roomX{0.0}; // the rooms' x ranges, walls between them: x0, x1, wall, x1 + t, ...
            for (int i = 0; i < rooms; ++i)
            {
                if (i > 0)
                    roomX.push_back(mm(roomX.back() + o.wallThickness));
                roomX.push_back(mm(roomX.back() + b.uniform(o.minRoomSize, o.maxRoomSize)));
            }
            addWalls(b, o, roomX, depth, out);
            for (int i = 0; i < rooms; ++i)
            {
                const Rect room{roomX[2 * i], 0.0, roomX[2 * i + 1], depth};
                out.rooms.emplace_back(room.x0, room.y0, room.x1, room.y1);
                const double area = (room.x1 - room.x0) * (room.y1 - room.y0);
                const int count = static_cast<int>(std::lround(o.objectsPerSquareMetre * area));
                for (int k = 0; k < 20 * count; ++k)
                    tryFurniture(b, o, room, "r" + std::to_string(i) + "_" + std::to_string(k));
            }
            // People walk between two free places of the furnished world.
            out.world = parseWorld(b.out().str(), "generated_" + std::to_string(seed));
            const FreeSpaceGrid grid(out.world, FootprintBody{0.3, 0.0, 1.75}, 0.2);
            std::ostringstream people;
            people << std::fixed << std::setprecision(3);
            for (int i = 0; i < o.people; ++i)
            {
                const auto a = grid.randomFree(b.rng());
                const auto e = a ? grid.randomReachable(*a, b.rng()) : std::nullopt;
                if (!a || !e)
                    break;
                people << (i == 0 ? "people:\n" : "") << "  - {name: person_" << i << ", start: [" << a->x() << ", "
                       << a->y() << "], end: [" << e->x() << ", " << e->y() << "], speed: " << b.uniform(0.6, 1.3)
                       << ", start_time: " << b.uniform(0.0, 20.0) << "}\n";
            }
            out.yaml = b.out().str() + people.str();
            out.world = parseWorld(out.yaml, "generated_" + std::to_string(seed));
            return out;
        }

        namespace
        {
            /** Whether a person walks from a to b without touching a static object (every 0.1 m free). */
            bool legFree(const FreeSpaceGrid &grid, const Eigen::Vector2d &a, const Eigen::Vector2d &b)
            {
                const int steps = std::max(1, int(std::ceil((b - a).norm() / 0.1)));
                for (int k = 0; k <= steps; ++k)
                    if (!grid.isFree(a + (b - a) * (double(k) / steps)))
                        return false;
                return true;
            }

            bool routeFree(const FreeSpaceGrid &grid, const std::vector<Eigen::Vector2d> &route)
            {
                for (std::size_t i = 1; i < route.size(); ++i)
                    if (!legFree(grid, route[i - 1], route[i]))
                        return false;
                return true;
            }

            /** A point drawn uniformly within \e radius of \e centre. */
            Eigen::Vector2d near(const Eigen::Vector2d &centre, double radius, std::mt19937 &rng)
            {
                std::uniform_real_distribution<double> u(0.0, 1.0);
                const double r = radius * std::sqrt(u(rng)), a = 2.0 * M_PI * u(rng);
                return centre + r * Eigen::Vector2d(std::cos(a), std::sin(a));
            }

            /** The route of walker \e kind (0 head-on, 1 from the side, 2 wandering), or empty. */
            std::vector<Eigen::Vector2d> drawRoute(int kind, const FreeSpaceGrid &grid, const Eigen::Vector2d &start,
                                                   const Eigen::Vector2d &goal, std::mt19937 &rng)
            {
                std::uniform_real_distribution<double> u(0.0, 1.0);
                const Eigen::Vector2d line = goal - start;
                const double length = line.norm();
                const Eigen::Vector2d along = length > 1e-6 ? Eigen::Vector2d(line / length) : Eigen::Vector2d(1, 0);
                const Eigen::Vector2d across(-along.y(), along.x());
                std::vector<Eigen::Vector2d> route;
                if (kind == 0)
                {
                    // From near the goal towards the robot, as far along its way as the furniture lets it.
                    route = {near(goal, 1.5, rng), near(start + (0.3 + 0.4 * u(rng)) * line, 1.0, rng),
                             near(start, 1.5, rng)};
                    if (!routeFree(grid, route))
                        route.pop_back();
                }
                else if (kind == 1)
                {
                    const Eigen::Vector2d mid = start + (0.2 + 0.6 * u(rng)) * line;
                    const double side = 1.5 + 2.0 * u(rng), other = 1.5 + 2.0 * u(rng);
                    route = {mid - side * across, near(mid, 0.3, rng), mid + other * across};
                }
                else
                {
                    // Between places 1.5-4 m apart, turning at the middle one.
                    const auto a = grid.randomFree(rng);
                    if (!a)
                        return {};
                    route = {*a};
                    for (int i = 0; i < 2; ++i)
                        route.push_back(near(route.back(), 4.0, rng));
                }
                if (route.size() < 2 || !routeFree(grid, route))
                    return {};
                return route;
            }
        } // namespace

        std::vector<CrossingPerson> generateWalkers(const World &world, const Eigen::Vector2d &start,
                                                    const Eigen::Vector2d &goal, std::mt19937 &rng,
                                                    const WalkerOptions &o)
        {
            const FreeSpaceGrid grid(world, FootprintBody{0.3, 0.0, 1.75}, 0.1);
            std::uniform_real_distribution<double> u(0.0, 1.0);
            std::vector<CrossingPerson> people;
            for (int i = 0; i < o.count; ++i)
            {
                std::vector<Eigen::Vector2d> route;
                for (int attempt = 0; attempt < 300 && route.empty(); ++attempt)
                {
                    route = drawRoute(i % 3, grid, start, goal, rng);
                    // It stands at its first point from power-on: not where the robot is parked.
                    if (!route.empty() && (route.front() - start).norm() < o.startClearance)
                        route.clear();
                }
                if (route.empty())
                    continue;
                CrossingPerson p;
                p.name = "walker_" + std::to_string(i);
                p.route = route;
                p.start_world = route.front();
                p.end_world = route.back();
                p.speed = o.minSpeed + (o.maxSpeed - o.minSpeed) * u(rng);
                p.startTime = o.minStartTime + (o.maxStartTime - o.minStartTime) * u(rng);
                // Between two places: it stands a while at each end, then walks back (nobody stands in a doorway
                // for good); or, without walkOn, once along its route and it stays where it ends.
                p.pingPong = o.walkOn;
                auto endPause = [&]() { return o.minEndPause + (o.maxEndPause - o.minEndPause) * u(rng); };
                // It stops at its middle point (a route of three), or just turns there.
                const double middle = u(rng) < 0.5 ? o.maxPause * u(rng) : 0.0;
                p.pauses = {o.walkOn ? endPause() : 0.0};
                if (route.size() > 2)
                    p.pauses.push_back(middle);
                p.pauses.push_back(o.walkOn ? endPause() : 0.5 + o.maxPause * u(rng));
                people.push_back(p);
            }
            return people;
        }

        std::string peopleYaml(const std::vector<CrossingPerson> &people)
        {
            std::ostringstream y;
            y << std::fixed << std::setprecision(3);
            for (std::size_t i = 0; i < people.size(); ++i)
            {
                const CrossingPerson &p = people[i];
                y << (i == 0 ? "people:\n" : "") << "  - {name: " << p.name << ", ";
                if (p.route.size() >= 2)
                {
                    y << "route: [";
                    for (std::size_t k = 0; k < p.route.size(); ++k)
                        y << (k ? ", " : "") << "[" << p.route[k].x() << ", " << p.route[k].y() << "]";
                    y << "], pauses: [";
                    for (std::size_t k = 0; k < p.pauses.size(); ++k)
                        y << (k ? ", " : "") << p.pauses[k];
                    y << "]";
                }
                else
                    y << "start: [" << p.start_world.x() << ", " << p.start_world.y() << "], end: [" << p.end_world.x()
                      << ", " << p.end_world.y() << "]";
                y << ", speed: " << p.speed << ", start_time: " << p.startTime
                  << ", ping_pong: " << (p.pingPong ? "true" : "false") << "}\n";
            }
            return y.str();
        }

        FreeSpaceGrid::FreeSpaceGrid(const World &world, const FootprintBody &body, double resolution)
            : resolution_(resolution)
        {
            World statics = world;
            statics.people.clear();
            const auto bounds = statics.bounds();
            origin_ = bounds.first.head<2>();
            nx_ = std::max<long>(1, std::lround(std::ceil((bounds.second.x() - origin_.x()) / resolution)));
            ny_ = std::max<long>(1, std::lround(std::ceil((bounds.second.y() - origin_.y()) / resolution)));
            component_.assign(nx_ * ny_, -1);
            for (long c = 0; c < nx_ * ny_; ++c)
            {
                const Eigen::Vector2d p = centreOf(c);
                component_[c] = statics.collides(p.x(), p.y(), body.radius, body.zMin, body.zMax) ? -1 : 0;
            }
            label();
        }

        void FreeSpaceGrid::label()
        {
            std::vector<long> stack;
            int next = 1;
            for (auto &l : component_)
                if (l == 0)
                    l = -2; // free, not labelled yet
            for (long seed = 0; seed < nx_ * ny_; ++seed)
            {
                if (component_[seed] != -2)
                    continue;
                component_[seed] = next;
                stack.assign(1, seed);
                while (!stack.empty())
                {
                    const long c = stack.back();
                    stack.pop_back();
                    const long x = c % nx_, y = c / nx_;
                    const long neighbours[4] = {x > 0 ? c - 1 : -1, x + 1 < nx_ ? c + 1 : -1, y > 0 ? c - nx_ : -1,
                                                y + 1 < ny_ ? c + nx_ : -1};
                    for (long n : neighbours)
                        if (n >= 0 && component_[n] == -2)
                        {
                            component_[n] = next;
                            stack.push_back(n);
                        }
                }
                ++next;
            }
        }

        long FreeSpaceGrid::cellOf(const Eigen::Vector2d &p) const
        {
            const long x = static_cast<long>(std::floor((p.x() - origin_.x()) / resolution_));
            const long y = static_cast<long>(std::floor((p.y() - origin_.y()) / resolution_));
            return x < 0 || y < 0 || x >= nx_ || y >= ny_ ? -1 : y * nx_ + x;
        }

        Eigen::Vector2d FreeSpaceGrid::centreOf(long c) const
        {
            return origin_ + resolution_ * Eigen::Vector2d(c % nx_ + 0.5, c / nx_ + 0.5);
        }

        bool FreeSpaceGrid::isFree(const Eigen::Vector2d &p) const
        {
            const long c = cellOf(p);
            return c >= 0 && component_[c] > 0;
        }

        bool FreeSpaceGrid::reachable(const Eigen::Vector2d &a, const Eigen::Vector2d &b) const
        {
            const long ca = cellOf(a), cb = cellOf(b);
            return ca >= 0 && cb >= 0 && component_[ca] > 0 && component_[ca] == component_[cb];
        }

        std::optional<Eigen::Vector2d> FreeSpaceGrid::randomFree(std::mt19937 &rng) const
        {
            // The largest component: the open floor, not a pocket between pieces of furniture.
            std::vector<long> size;
            for (int l : component_)
                if (l > 0)
                {
                    if (static_cast<std::size_t>(l) >= size.size())
                        size.resize(l + 1, 0);
                    ++size[l];
                }
            if (size.empty())
                return std::nullopt;
            const long largest = std::max_element(size.begin(), size.end()) - size.begin();
            for (long c = 0; c < nx_ * ny_; ++c)
                if (component_[c] == largest)
                    return randomReachable(centreOf(c), rng);
            return std::nullopt;
        }

        std::optional<Eigen::Vector2d> FreeSpaceGrid::randomReachable(const Eigen::Vector2d &from,
                                                                      std::mt19937 &rng) const
        {
            const long start = cellOf(from);
            if (start < 0 || component_[start] <= 0)
                return std::nullopt;
            std::vector<long> same;
            for (long c = 0; c < nx_ * ny_; ++c)
                if (component_[c] == component_[start])
                    same.push_back(c);
            return centreOf(same[std::uniform_int_distribution<std::size_t>(0, same.size() - 1)(rng)]);
        }
    } // namespace sim
} // namespace arcnav
