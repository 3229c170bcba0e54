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

#ifndef ARCNAV_CLI_COMMANDS_
#define ARCNAV_CLI_COMMANDS_

#include <functional>
#include <string>
#include <vector>

#include <CLI/CLI.hpp>

namespace arcnav_cli
{
    /** \brief Adds one subcommand (its options and its callback) to the application. */
    using Register = std::function<void(CLI::App &)>;

    /** \brief `arcnav map`: build a map from depth images, point clouds or a scan graph. */
    void registerMap(CLI::App &app);
    /** \brief `arcnav slice`: export a height band as a ROS map_server map plus a missed-voxel report. */
    void registerSlice(CLI::App &app);
    /** \brief `arcnav plan`: plan a path on a map with 2BIT* or any OMPL geometric planner. */
    void registerPlan(CLI::App &app);
    /** \brief `arcnav info`: print a map's size, bounds, resolution and memory. */
    void registerInfo(CLI::App &app);
    /** \brief `arcnav demo`: the navigation stack on a simulated robot (demos/nav). */
    void registerDemo(CLI::App &app);
    /** \brief `arcnav demo-batch`: the demo in generated indoor worlds. */
    void registerDemoBatch(CLI::App &app);
    /** \brief `arcnav compare-2d`: 2D-slice planning vs 3D-map planning, collisions with the true world. */
    void registerCompare2d(CLI::App &app);

    /** \brief Every subcommand, in the order `arcnav --help` lists them; a new one (e.g. `demo`) is one more line. */
    inline const std::vector<Register> &subcommands()
    {
        static const std::vector<Register> all = {registerMap,  registerSlice,     registerPlan,     registerInfo,
                                                  registerDemo, registerDemoBatch, registerCompare2d};
        return all;
    }

    /** \brief Parse "a,b,c" or "a b c" into numbers; throws arcnav::Error naming \e what otherwise. */
    std::vector<double> parseNumbers(const std::string &text, const std::string &what);

    /** \brief Progress on stderr, on the one bar of arcnav::ProgressBar::standardError(). */
    void progress(const std::string &label, double fraction);

    /** \brief Ends a progress bar's line if one is open (before printing anything else on stderr or stdout). */
    void endProgressLine();
} // namespace arcnav_cli

#endif
