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

// arcnav info: a map's size, bounds, resolution and memory.

#include <iomanip>
#include <iostream>
#include <memory>

#include "Commands.h"
#include "arcnav/mapping/MapIO.h"

namespace arcnav_cli
{
    void registerInfo(CLI::App &app)
    {
        auto path = std::make_shared<std::string>();
        CLI::App *sub = app.add_subcommand("info", "Print a map's size, bounds, resolution and memory");
        sub->add_option("map", *path, "Map (.bt or .ot)")->required();
        sub->callback(
            [path]
            {
                const auto tree = arcnav::loadMap(*path);
                const auto i = arcnav::mapInfo(*tree);
                std::cout << std::fixed << std::setprecision(3);
                std::cout << "map:            " << *path << "\n";
                std::cout << "resolution:     " << i.resolution << " m\n";
                std::cout << "nodes:          " << i.nodes << " (" << i.leaves << " leaves: " << i.occupiedLeaves
                          << " occupied, " << i.freeLeaves << " free)\n";
                std::cout << "bounds min:     " << i.min[0] << " " << i.min[1] << " " << i.min[2] << " m\n";
                std::cout << "bounds max:     " << i.max[0] << " " << i.max[1] << " " << i.max[2] << " m\n";
                std::cout << "size:           " << i.max[0] - i.min[0] << " x " << i.max[1] - i.min[1] << " x "
                          << i.max[2] - i.min[2] << " m\n";
                std::cout << "occupied:       " << i.occupiedVolume << " m^3\n";
                std::cout << "free:           " << i.freeVolume << " m^3\n";
                std::cout << "threshold:      " << i.occupancyThreshold << "\n";
                std::cout << "memory:         " << std::setprecision(2) << i.memoryBytes / 1048576.0 << " MiB\n";
            });
    }
} // namespace arcnav_cli
