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

// Planning problems in 3D maps, through the 3D-world layer: a robot body in an OctoMap (a map file, or a simulator
// world voxelized into a fully known map), with arcnav::makeWorld's validity checker and motion validator.
#ifndef ARCNAV_PROBLEMS_MAP_PROBLEMS_
#define ARCNAV_PROBLEMS_MAP_PROBLEMS_

#include <memory>
#include <string>
#include <vector>

#include <octomap/OcTree.h>

#include <arcnav/sim/World.h>

#include "arcnav/problems/AbstractProblems.h"
#include "arcnav/problems/MapProblemOptions.h"

namespace arcnav
{
    namespace problems
    {
        /** \brief The static objects of a simulator world (boxes, cylinders, the floor; not its people) as a fully
            known OcTree at `resolution`: every voxel of the world's bounds (z from 0) is occupied when an object
            may overlap it (conservatively: an object within half the voxel's horizontal diagonal of its centre
            column, in the voxel's height range) and free otherwise; with a floor, a layer of occupied voxels lies
            just below z = 0. Throws std::invalid_argument for a resolution outside [0.01, 1] m or an empty world. */
        std::shared_ptr<octomap::OcTree> voxelizeWorld(const sim::World &world, double resolution);

        /** \brief The problem of planning `options.robot` from `options.start` to `options.goal` in `map` (bounds:
            the map's known voxels), path length objective. The returned problem has no BoxWorld (world is null):
            its ground truth is the map itself. Throws std::invalid_argument naming the option (robot, space,
            engine, unknown, start, goal, height) on a bad value or a start or goal in collision. */
        Problem makeMapProblem(const octomap::OcTree &map, const MapProblemOptions &options, const std::string &name);
    } // namespace problems
} // namespace arcnav

#endif // ARCNAV_PROBLEMS_MAP_PROBLEMS_
