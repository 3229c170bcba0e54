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

// arcnav slice: a height band as a ROS map_server map (.pgm + .yaml), the missed-voxel report and a PNG.

#include <filesystem>
#include <iostream>
#include <memory>

#include "Commands.h"
#include "arcnav/common/Error.h"
#include "arcnav/figures/Caption.h"
#include "arcnav/mapping/MapIO.h"
#include "arcnav/mapping/Slice.h"

namespace arcnav_cli
{
    namespace
    {
        struct SliceArgs
        {
            std::string map, output, png, report;
            arcnav::SliceOptions options;
            int scale{2};
        };

        std::string stem(const std::string &path)
        {
            const auto dot = path.rfind('.');
            return dot == std::string::npos || path.find('/', dot) != std::string::npos ? path : path.substr(0, dot);
        }
    } // namespace

    void registerSlice(CLI::App &app)
    {
        auto a = std::make_shared<SliceArgs>();
        CLI::App *sub = app.add_subcommand("slice", "Export a height band of a map as a ROS map_server 2D map, "
                                                    "with a report and picture of what the band misses");
        sub->add_option("--map", a->map, "Map (.bt or .ot)")->required();
        sub->add_option("-o,--output", a->output, "map_server .yaml to write (the .pgm goes beside it)")->required();
        sub->add_option("--band-min", a->options.bandMin, "Lower edge of the height band (m)")->required();
        sub->add_option("--band-max", a->options.bandMax, "Upper edge of the height band (m)")->required();
        sub->add_option("--robot-min", a->options.robotMin, "Bottom of the robot (m) for the missed-voxel report");
        sub->add_option("--robot-max", a->options.robotMax, "Top of the robot (m) for the missed-voxel report");
        sub->add_option("--png", a->png, "Picture to write (default: <output>.png)");
        sub->add_option("--report", a->report, "Missed voxels CSV (default: <output>_missed.csv)");
        sub->add_option("--scale", a->scale, "Pixels per cell in the PNG")
            ->capture_default_str()
            ->check(CLI::Range(1, 16));
        sub->callback(
            [a]
            {
                a->options.validate();
                const auto tree = arcnav::loadMap(a->map);
                const arcnav::Slice slice = arcnav::makeSlice(*tree, a->options);
                const std::string pgm = arcnav::writeMapServer(slice, a->output);
                const std::string png = a->png.empty() ? stem(a->output) + ".png" : a->png;
                const std::string report = a->report.empty() ? stem(a->output) + "_missed.csv" : a->report;
                arcnav::figures::Caption caption;
                caption.title = std::filesystem::path(a->map).filename().string() + ": 2D slice";
                caption.legend = arcnav::figures::sliceLegend(slice.options);
                caption.metresPerPixel = slice.resolution / a->scale;
                caption.notes = {"north up"};
                arcnav::writePng(png, arcnav::figures::annotate(arcnav::renderSlice(slice, a->scale), caption));
                arcnav::writeMissedReport(slice, report);
                std::size_t occupied = 0, free = 0;
                for (auto c : slice.cells)
                {
                    occupied += c == 100;
                    free += c == 0;
                }
                std::cout << "wrote " << a->output << " and " << pgm << ": " << slice.width << " x " << slice.height
                          << " cells at " << slice.resolution << " m (" << occupied << " occupied, " << free
                          << " free)\n";
                std::cout << "missed: " << slice.missed.size() << " occupied voxels in " << slice.missedColumns()
                          << " columns outside the band but inside the robot's height -> " << report << ", " << png
                          << "\n";
            });
    }
} // namespace arcnav_cli
