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

namespace arcnav
{
    namespace sim
    {
        namespace
        {
            // The lab: a 10 m x 8 m room (inside x in [0, 10], y in [0, 8]) with three tables (tops at 0.75 m: above
            // a depth sensor at 0.25 m, below the 1.0 m robot top), chairs (seats at 0.45 m), a shelf, a pillar, a
            // bin and a low bench. A person crosses the room along x = 6.3 m. The strip x in [1.5, 7], y in [1, 2.5]
            // is free for test drives.
            const char *const LAB_YAML = R"(name: lab
floor: true
objects:
  - {type: room, name: walls, min: [0, 0], max: [10, 8], height: 2.5, thickness: 0.1}
  - {type: table, name: table_a, center: [2.5, 6.0], size: [1.6, 0.8], height: 0.75}
  - {type: table, name: table_b, center: [7.5, 6.0], size: [1.6, 0.8], height: 0.75}
  - {type: table, name: table_c, center: [5.0, 4.0], size: [1.2, 1.2], height: 0.75}
  - {type: chair, name: chair_a, center: [2.5, 5.25], yaw: 1.5707963267948966}
  - {type: chair, name: chair_b, center: [7.5, 5.25], yaw: 1.5707963267948966}
  - {type: chair, name: chair_c_south, center: [5.0, 3.1], yaw: 1.5707963267948966}
  - {type: chair, name: chair_c_north, center: [5.0, 4.9], yaw: -1.5707963267948966}
  - {type: box, name: shelf, center: [9.75, 2.0, 0.9], size: [0.4, 1.6, 1.8]}
  - {type: box, name: bench, center: [0.5, 3.0, 0.2], size: [0.6, 1.2, 0.4]}
  - {type: cylinder, name: pillar, center: [8.0, 1.5], radius: 0.15, height: 2.5}
  - {type: cylinder, name: bin, center: [0.6, 0.6], radius: 0.2, height: 0.5}
people:
  - {name: person, start: [6.3, 7.5], end: [6.3, 0.5], speed: 0.8, start_time: 16.7, ping_pong: false}
)";

            // The corridor: 20 m x 2 m (inside x in [0, 20], y in [0, 2]) with a cabinet, a bench whose seat is
            // above sensor height, and a pillar; a person walks the length of it from t = 60 s, after `arcnav demo
            // --world corridor` has reached its goal (walking from t = 2 s, the person crossed the robot's mapping
            // drive head-on: it touched the robot and left occupied voxels round the default goal, so planning
            // failed).
            const char *const CORRIDOR_YAML = R"(name: corridor
floor: true
objects:
  - {type: room, name: walls, min: [0, 0], max: [20, 2], height: 2.5, thickness: 0.1}
  - {type: box, name: cabinet, center: [6.0, 0.25, 0.5], size: [0.8, 0.5, 1.0]}
  - {type: table, name: bench, center: [12.0, 1.75], size: [1.2, 0.4], height: 0.5}
  - {type: cylinder, name: pillar, center: [16.0, 0.2], radius: 0.15, height: 2.5}
people:
  - {name: person, start: [19.0, 1.0], end: [1.0, 1.0], speed: 1.0, start_time: 60.0, ping_pong: true}
)";
        } // namespace

        std::vector<std::string> builtinWorldNames()
        {
            return {"lab", "corridor"};
        }

        std::string builtinWorldYaml(const std::string &name)
        {
            if (name == "lab")
                return LAB_YAML;
            if (name == "corridor")
                return CORRIDOR_YAML;
            throw Error("<built-in worlds>", "name", "expected 'lab' or 'corridor'", "'" + name + "'");
        }

        World builtinWorld(const std::string &name)
        {
            return parseWorld(builtinWorldYaml(name), "<built-in " + name + ">");
        }

        World namedWorld(const std::string &nameOrPath)
        {
            for (const auto &name : builtinWorldNames())
                if (name == nameOrPath)
                    return builtinWorld(name);
            return loadWorld(nameOrPath);
        }
    } // namespace sim
} // namespace arcnav
