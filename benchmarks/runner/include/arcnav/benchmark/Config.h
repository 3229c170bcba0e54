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

// Problem-set configuration of the benchmark runner: a YAML file that names the problems, the planners and
// the benchmark request (time limit, memory limit, run count, progress sampling).
#ifndef ARCNAV_BENCHMARK_CONFIG_
#define ARCNAV_BENCHMARK_CONFIG_

#include <array>
#include <cstdint>
#include <limits>
#include <map>
#include <stdexcept>
#include <string>
#include <vector>

#include <arcnav/common/Error.h>
#include <arcnav/problems/MapProblemOptions.h>

namespace arcnav
{
    namespace benchmark
    {
        /** \brief A rigid body (robot mesh) among obstacles (world mesh) in SE(3), or in SE(2) for OMPL.app's 2D
            problems: the problem of an OMPL.app .cfg file (see OmplAppConfig.h). Poses are positions plus
            axis-angle rotations, as OMPL.app writes them (planar: x, y and theta about z). */
        struct MeshProblemSpec
        {
            /** \brief OMPL.app's 2D problems (start and goal with x, y, theta only): SE(2) or a car's space. */
            bool planar{false};
            /** \brief Planar problems' space (OMPL.app's `statespace`): se2, dubins, dubinssymmetric or reedsshepp. */
            std::string stateSpace{"se2"};
            /** \brief Turning radius of the dubins and reedsshepp spaces (OMPL.app's `turningradius`). */
            double turningRadius{1.0};
            /** \brief Distance to the goal state that counts as reaching it (OMPL.app's `threshold`). */
            double goalThreshold{1e-6};
            /** \brief length, max_min_clearance or mechanical_work (OMPL.app's objectives). */
            std::string objective{"length"};
            /** \brief How states and motions are checked (see MeshProblem.h): discrete (OMPL.app's: one FCL collide
                per state, OMPL's discrete motion validator at the space's resolution), conservative (a clearance
                margin and a motion step derived from the robot's size: no contact between checked states) or
                continuous (FCL's continuous collision check of every motion). */
            std::string collisionChecking{"discrete"};
            /** \brief Other [problem] keys, which OMPL.app hands to every planner's space information and valid-state
                sampler (e.g. longest_valid_segment_fraction): key -> value, and key -> "file:line: [problem] key". */
            std::map<std::string, std::string> context;
            std::map<std::string, std::string> contextWhere;
            /** \brief The robot's mesh file (resolved against the .cfg's folder). */
            std::string robotMesh;
            /** \brief The obstacles' mesh file (resolved); empty: no obstacles. */
            std::string worldMesh;
            /** \brief "file:line: [problem] robot" / "... world", for messages raised when the meshes are read. */
            std::string robotWhere;
            std::string worldWhere;
            std::array<double, 3> startPosition{{0.0, 0.0, 0.0}};
            /** \brief Rotation axis (x, y, z; need not be unit length) and angle in radians. */
            std::array<double, 4> startAxisAngle{{0.0, 0.0, 1.0, 0.0}};
            std::array<double, 3> goalPosition{{0.0, 0.0, 0.0}};
            std::array<double, 4> goalAxisAngle{{0.0, 0.0, 1.0, 0.0}};
            /** \brief Position bounds (volume.min/max.*); without them the bounding box of the world mesh and of
                the start and goal positions, as OMPL.app does. */
            bool hasVolume{false};
            std::array<double, 3> volumeMin{{0.0, 0.0, 0.0}};
            std::array<double, 3> volumeMax{{0.0, 0.0, 0.0}};
            /** \brief Cost threshold of the path-length objective (objective.threshold); NaN: none (0). */
            double objectiveThreshold{std::numeric_limits<double>::quiet_NaN()};
            /** \brief Valid-state sampler: uniform, gaussian, obstacle_based, max_clearance or bridge_test. */
            std::string sampler{"uniform"};
        };

        /** \brief One problem of a set. Which of the optional fields matter depends on `kind`. */
        struct ProblemSpec
        {
            /** \brief Unique name within the set; becomes the experiment name in the log and the database. */
            std::string name;
            /** \brief random_boxes, wall_gap, start_enclosure, goal_enclosure, double_enclosure, se2_boxes,
                se3_boxes, dubins_boxes, reeds_shepp_boxes, grid_map, kinematic_chain, hypercube_corridor, octomap or
                sim_world; se3_mesh or se2_mesh for the problem of a .cfg file. */
            std::string kind;
            /** \brief Where the entry was read ("file:line"), for messages raised after parsing. */
            std::string where;
            unsigned int dimension{0u};
            std::uint32_t seed{1u};
            unsigned int numBoxes{0u};
            double obstacleFraction{0.3};
            double gapWidth{0.1};
            double wallThickness{0.05};
            double enclosureHalfSize{0.1};
            double opening{0.05};
            double turningRadius{0.08};
            /** \brief kinematic_chain: links, the channel's half-width (0: log(N) / N) and wall segments per side
                (0: N - 1). */
            unsigned int links{10u};
            double chainGap{0.0};
            unsigned int wallSegments{0u};
            /** \brief hypercube_corridor: the tube's half-width. */
            double corridorWidth{0.1};
            /** \brief grid_map: the ASCII map file, resolved against the configuration file's folder. */
            std::string mapFile;
            /** \brief Seconds per run (the set's time_limit unless the problem overrides it). */
            double timeLimit{1.0};
            /** \brief se3_mesh and se2_mesh (the kinds of a .cfg problem): the meshes, poses, bounds and checking. */
            MeshProblemSpec mesh;
            /** \brief octomap and sim_world (3D maps through the 3D-world layer). */
            struct Map
            {
                /** \brief octomap: the map file (.bt/.ot), resolved against the config's folder. */
                std::string file;
                /** \brief sim_world: a built-in simulator world ("lab", "corridor") or a world YAML file. */
                std::string world;
                /** \brief sim_world: voxel size of the voxelized world (m). */
                double resolution{0.05};
                /** \brief The robot, space, engine, start and goal, as for `arcnav plan`. */
                problems::MapProblemOptions options;
            } map;
        };

        /** \brief A whole configuration file. */
        struct ProblemSet
        {
            /** \brief The file it was read from (as given). */
            std::string file;
            /** \brief The set's name (field `name`). */
            std::string name;
            double timeLimit{1.0};
            double memoryLimit{4096.0};
            unsigned int runs{50u};
            double timeBetweenUpdates{0.001};
            bool simplify{false};
            std::uint32_t seed{1u};
            /** \brief Planner names in the order of the file, after dropping those this build lacks. */
            std::vector<std::string> planners;
            /** \brief Planners of the file that this build's OMPL does not have (skipped, with a warning). */
            std::vector<std::string> unavailablePlanners;
            /** \brief Planner name -> parameter name -> value, applied with Planner::params().setParam(). */
            std::map<std::string, std::map<std::string, std::string>> plannerParameters;
            /** \brief Planner instance name -> registry name, for instances whose name (in the log and for
                --planner) is not the registry's: a .cfg's renamed or repeated planners. Absent: the same. */
            std::map<std::string, std::string> plannerTypes;
            /** \brief Planner instance name -> a .cfg's per-planner `problem.*` keys (sampler, objective.threshold,
                space-information and sampler parameters), applied on top of the problem's own while the instance runs;
                and where each was set. */
            std::map<std::string, std::map<std::string, std::string>> plannerContext;
            std::map<std::string, std::map<std::string, std::string>> plannerContextWhere;
            /** \brief What the reader skipped or ignored and the user should know ("file:line: ..."), e.g. a .cfg's
                planner key that no OMPL planner has. Printed by the runner. */
            std::vector<std::string> warnings;
            /** \brief Planner name -> parameter name -> where it was set ("file:line: [planner] key"), for messages
                about a parameter a planner rejects (.cfg sets). */
            std::map<std::string, std::map<std::string, std::string>> parameterWhere;
            /** \brief Where the log goes when --out is not given ("" = the working directory). A .cfg's `output`
                or, as in OMPL.app, the .cfg's folder. */
            std::string defaultOutDir;
            /** \brief Solution paths to write next to the log: none, all (every run's) or shortest (the shortest
                exact solution of each planner), as OMPL.app's `save_paths`. */
            std::string savePaths{"none"};
            std::vector<ProblemSpec> problems;
        };

        /** \brief Reads and validates a configuration file: YAML, or an OMPL.app benchmark configuration when the
            name ends in ".cfg" (see OmplAppConfig.h). Throws arcnav::Error. */
        ProblemSet loadProblemSet(const std::string &path);

        /** \brief Parses configuration text; `label` names it in messages and `baseDir` resolves relative paths. */
        ProblemSet parseProblemSet(const std::string &text, const std::string &label, const std::string &baseDir);

        /** \brief The problem kinds the runner knows. */
        const std::vector<std::string> &problemKinds();
    } // namespace benchmark
} // namespace arcnav

#endif // ARCNAV_BENCHMARK_CONFIG_
