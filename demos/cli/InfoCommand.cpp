/* Authors: ARC Nav authors. BSD licence, see the repository's LICENSE. */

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
