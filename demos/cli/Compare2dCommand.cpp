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

// `arcnav compare-2d`: plan in the lab once on the 2D slice at sensor height and once in the 3D map, count each
// path's collisions with the true 3D world.

#include <iomanip>
#include <iostream>
#include <memory>

#include "arcnav/nav/Navigator.h"
#include "Commands.h"

namespace arcnav_cli
{
    void registerCompare2d(CLI::App &app)
    {
        struct Args
        {
            std::string out{"arcnav_compare2d_out"};
            bool shortMode{false};
            unsigned int seed{1};
            double planTime{2.0};
        };
        auto a = std::make_shared<Args>();
        CLI::App *sub = app.add_subcommand(
            "compare-2d", "Plan in the lab on the 2D slice and in the 3D map; count collisions with the true world");
        sub->add_option("--out", a->out, "Output folder (default arcnav_compare2d_out)");
        sub->add_flag("--short", a->shortMode, "Downscaled camera");
        sub->add_option("--seed", a->seed, "Seed (default 1)");
        sub->add_option("--plan-time", a->planTime, "Budget per plan [s] (default 2)");
        sub->callback(
            [a]
            {
                arcnav::nav::Compare2dOptions o;
                o.outDir = a->out;
                o.shortMode = a->shortMode;
                o.seed = a->seed;
                o.planTime = a->planTime;
                o.log = [](const std::string &line)
                {
                    endProgressLine();
                    std::cerr << line << std::endl;
                };
                o.progress = [](const std::string &label, double f) { progress(label, f); };
                const auto r = arcnav::nav::runCompare2d(o);
                endProgressLine();
                auto row = [](const char *name, const arcnav::nav::PlanCheck &c)
                {
                    std::cout << "  " << std::left << std::setw(22) << name << (c.solved ? "solved" : "NO PATH")
                              << std::fixed << std::setprecision(2) << "  length " << c.length << " m  collisions "
                              << c.collisionStretches << " (" << c.collisionLength << " m of path)";
                    if (!c.hitObjects.empty())
                    {
                        std::cout << "  hits:";
                        for (const auto &h : c.hitObjects)
                            std::cout << ' ' << h;
                    }
                    std::cout << '\n';
                };
                std::cout << "arcnav compare-2d: lab, from (" << r.start.x() << ", " << r.start.y() << ") to ("
                          << r.goal.x() << ", " << r.goal.y() << "), robot r = 0.30 m, 1.0 m tall\n";
                row("2D slice at 0.25 m", r.plan2d);
                row("3D map (2BIT*, SE2)", r.plan3d);
                std::cout << "  picture: " << r.png << '\n';
                if (!r.plan3d.solved || r.plan3d.collisionStretches > 0)
                    throw CLI::RuntimeError("arcnav compare-2d: the 3D plan failed or collided", 4);
            });
    }
} // namespace arcnav_cli
