/* Authors: ARC Nav authors. BSD licence, see the repository's LICENSE. */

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
    /** \brief `arcnav compare-2d`: 2D-slice planning vs 3D-map planning, collisions with the true world. */
    void registerCompare2d(CLI::App &app);

    /** \brief Every subcommand, in the order `arcnav --help` lists them; a new one (e.g. `demo`) is one more line. */
    inline const std::vector<Register> &subcommands()
    {
        static const std::vector<Register> all = {registerMap,  registerSlice, registerPlan,
                                                  registerInfo, registerDemo,  registerCompare2d};
        return all;
    }

    /** \brief Parse "a,b,c" or "a b c" into numbers; throws arcnav::Error naming \e what otherwise. */
    std::vector<double> parseNumbers(const std::string &text, const std::string &what);

    /** \brief Progress on stderr: "\r<label> [#####     ] 50%". */
    void progress(const std::string &label, double fraction);

    /** \brief Ends a progress bar's line if one is open (before printing anything else on stderr or stdout). */
    void endProgressLine();
} // namespace arcnav_cli

#endif
