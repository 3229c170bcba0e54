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

// arcnav: the command line of the 3D-world layer. Each subcommand lives in its own file and registers itself
// in Commands.h; errors in user input are arcnav::Error, printed with the subcommand's name, exit code 1.

#include <unistd.h>
#include <cstdlib>
#include <iostream>

#include <ompl/util/Console.h>

#include "Commands.h"
#include "arcnav/common/Error.h"
#include "arcnav/common/Progress.h"

namespace arcnav_cli
{
    void progress(const std::string &label, double fraction)
    {
        arcnav::ProgressBar::standardError().show(label, fraction);
    }

    void endProgressLine()
    {
        arcnav::ProgressBar::standardError().endLine();
    }
} // namespace arcnav_cli

int main(int argc, char **argv)
{
    CLI::App app{"arcnav: OctoMap worlds for OMPL planners - build maps, slice them, plan in them."};
    app.require_subcommand(1);
    app.set_version_flag("--version", "arcnav 0.1.0");
    for (const auto &add : arcnav_cli::subcommands())
        add(app);
    ompl::msg::setLogLevel(ompl::msg::LOG_WARN);
    const std::string first = argc > 1 ? argv[1] : "";
    if (!first.empty() && first[0] != '-' &&
        app.get_subcommands([&first](const CLI::App *sub) { return sub->check_name(first); }).empty())
    {
        std::string known;
        for (const auto *sub : app.get_subcommands({}))
            known += (known.empty() ? "" : ", ") + sub->get_name();
        std::cerr << "arcnav: error: unknown subcommand '" << first << "'; expected one of " << known << std::endl;
        return 1;
    }
    try
    {
        app.parse(argc, argv);
    }
    catch (const CLI::RuntimeError &e)
    {
        // Raised by a subcommand that ran but failed (e.g. no solution): CLI11 would exit silently.
        std::cerr << e.what() << std::endl;
        return e.get_exit_code();
    }
    catch (const CLI::ParseError &e)
    {
        return app.exit(e);
    }
    catch (const arcnav::Error &e)
    {
        std::string command = "arcnav";
        for (const auto *sub : app.get_subcommands())
            command += " " + sub->get_name();
        std::cerr << command << ": error: " << e.what() << std::endl;
        return 1;
    }
    catch (const std::exception &e)
    {
        std::cerr << "arcnav: unexpected error: " << e.what() << std::endl;
        return 2;
    }
    return 0;
}
