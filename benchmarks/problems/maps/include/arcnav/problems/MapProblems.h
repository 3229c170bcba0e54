// Planning problems in 3D maps, through the 3D-world layer: a robot body in an OctoMap (a map file, or a simulator
// world voxelized into a fully known map), with arcnav::makeWorld's validity checker and motion validator.
#ifndef ARCNAV_PROBLEMS_MAP_PROBLEMS_H
#define ARCNAV_PROBLEMS_MAP_PROBLEMS_H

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

#endif // ARCNAV_PROBLEMS_MAP_PROBLEMS_H
