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

#ifndef ARCNAV_SIM_INDOOR_WORLDS_
#define ARCNAV_SIM_INDOOR_WORLDS_

#include <cstdint>
#include <optional>
#include <random>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "arcnav/sim/World.h"

namespace arcnav
{
    namespace sim
    {
        /** \brief What generateIndoorWorld() builds: a row of rooms joined by doorways, furnished at random. */
        struct IndoorWorldOptions
        {
            int minRooms = 1;                    ///< at least this many rooms
            int maxRooms = 3;                    ///< at most this many rooms
            double minRoomSize = 6.0;            ///< each room side at least [m]
            double maxRoomSize = 20.0;           ///< each room side at most [m]
            double minDoorWidth = 0.8;           ///< narrowest doorway [m]
            double maxDoorWidth = 1.2;           ///< widest doorway [m]
            double wallHeight = 2.5;             ///< [m]
            double wallThickness = 0.1;          ///< [m]
            double objectsPerSquareMetre = 0.06; ///< furniture density (desks, tables, shelves, ... each count one)
            int people = 1;                      ///< people walking back and forth between two free points
            double keepClear = 0.35;             ///< free margin around each object's footprint and doorway [m]
        };

        /** \brief A generated world: the world, the YAML text it is read from (save it to run `arcnav demo --world`
            on it), its rooms' inside rectangles and its doorways' centres. */
        struct IndoorWorld
        {
            World world;                           ///< the world, as parseWorld(yaml) gives it
            std::string yaml;                      ///< its YAML text
            std::vector<Eigen::Vector4d> rooms;    ///< each room's inside: (xmin, ymin, xmax, ymax) [m]
            std::vector<Eigen::Vector2d> doorways; ///< centres of the doorways between rooms [m]
        };

        /** \brief A seeded indoor world: 6-20 m rooms in a row, joined by doorways 0.8-1.2 m wide; desks with chairs,
            meeting tables, chairs, cabinets, wall shelves with overhangs (boards above a ground robot's top),
            columns, crates; people crossing. The same seed and options give the same world (and YAML text). */
        IndoorWorld generateIndoorWorld(std::uint32_t seed, const IndoorWorldOptions &options = {});

        /** \brief How generateWalkers() places people. */
        struct WalkerOptions
        {
            int count = 3;              ///< walkers: head-on, from the side, wandering, then again in that order
            double minSpeed = 0.6;      ///< [m/s]
            double maxSpeed = 1.3;      ///< [m/s]
            double minStartTime = 15.0; ///< each sets off at a time drawn from [minStartTime, maxStartTime] [s]
            double maxStartTime = 45.0; ///< [s]
            double maxPause = 4.0;      ///< a stop on the way lasts up to this [s]
            /** \brief At each end of its route a walker stands for a time drawn from [minEndPause, maxEndPause],
                then walks the route back (a person going between two places); with walkOn false it stays at the
                route's end for good (the walkers of old). [s] */
            double minEndPause = 2.0;
            double maxEndPause = 8.0;
            bool walkOn = true;
            /** \brief Where a walker stands from power-on until it sets off (its route's first point) is at least
                this far from the robot's start [m]: nobody stands where a robot is parked. */
            double startClearance = 1.0;
        };

        /** \brief People that behave like people for a robot going from \e start to \e goal in \e world: walkers
            (CrossingPerson::route) that set off at random times (while the robot maps and drives) and walk their
            route, stand a while at its end and walk it back, again and again (WalkerOptions::walkOn): the first from
           near the goal towards the start (head-on), the second across the start-goal line (from the side), the third
           between random places on the open floor; each stops on its way (a pause at a route point) or turns (a route
           with a corner). Every leg keeps a person's footprint off the static objects. */
        std::vector<CrossingPerson> generateWalkers(const World &world, const Eigen::Vector2d &start,
                                                    const Eigen::Vector2d &goal, std::mt19937 &rng,
                                                    const WalkerOptions &options = {});

        /** \brief The YAML "people:" section of \e people (walkers with their routes and pauses). */
        std::string peopleYaml(const std::vector<CrossingPerson> &people);

        /** \brief A robot body for free-space questions: a vertical cylinder. */
        struct FootprintBody
        {
            double radius = 0.30; ///< [m]
            double zMin = 0.02;   ///< bottom, above the floor [m]
            double zMax = 1.0;    ///< top [m]
        };

        /** \brief The static cells of \e world (people left out) on a grid of \e resolution over its bounds, and
            which of them the body can stand in; answers reachability by a 4-connected flood fill. */
        class FreeSpaceGrid
        {
        public:
            /** \brief The grid of \e world for \e body. */
            FreeSpaceGrid(const World &world, const FootprintBody &body, double resolution = 0.1);

            /** \brief Whether the body can stand at \e p (the cell's centre nearest it is free). */
            bool isFree(const Eigen::Vector2d &p) const;
            /** \brief Whether the body can drive from \e a to \e b without touching a static obstacle. */
            bool reachable(const Eigen::Vector2d &a, const Eigen::Vector2d &b) const;
            /** \brief A free position drawn uniformly from the largest set of connected free cells (the open floor, not
                a pocket between furniture); none when no cell is free. */
            std::optional<Eigen::Vector2d> randomFree(std::mt19937 &rng) const;
            /** \brief A free position drawn from the free cells reachable from \e from (none when there is none). */
            std::optional<Eigen::Vector2d> randomReachable(const Eigen::Vector2d &from, std::mt19937 &rng) const;

        private:
            /** \brief The cell of \e p, or -1 outside the grid. */
            long cellOf(const Eigen::Vector2d &p) const;
            /** \brief The centre of cell \e c. */
            Eigen::Vector2d centreOf(long c) const;
            /** \brief The component (flood-fill label) of each free cell; -1 for occupied cells. */
            void label();

            /** \brief Grid origin (lower corner) [m]. */
            Eigen::Vector2d origin_;
            /** \brief Cell size [m]. */
            double resolution_;
            /** \brief Cells along x and y. */
            long nx_{0}, ny_{0};
            /** \brief Component label per cell, -1 where the body collides. */
            std::vector<int> component_;
        };
    } // namespace sim
} // namespace arcnav

#endif
