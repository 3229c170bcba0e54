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

// OMPL.app benchmark configurations (the INI files `ompl_benchmark` reads) as problem sets of the runner: one
// rigid-body problem ([problem]: robot and world meshes, start and goal poses in axis-angle form for SE(3) or x, y,
// theta for SE(2), volume, objective, sampler and context keys), the request ([benchmark]: time_limit, mem_limit,
// run_count, save_paths, output, simplify) and the planners ([planner]: `rrtconnect=` starts an instance,
// `rrtconnect.range=50` sets a parameter of the latest one, `problem.sampler=gaussian` a context key of it), read
// with ompl_benchmark's rules (see doc/benchmarks.md, "OMPL.app configurations").
#ifndef ARCNAV_BENCHMARK_OMPL_APP_CONFIG_
#define ARCNAV_BENCHMARK_OMPL_APP_CONFIG_

#include <map>
#include <string>
#include <vector>

#include "arcnav/benchmark/Config.h"

namespace arcnav
{
    namespace benchmark
    {
        /** \brief One `key=value` line of an INI file, in file order. */
        struct IniEntry
        {
            std::string section;
            std::string key;
            std::string value;
            int line{0};
        };

        /** \brief Splits INI text into entries: `[section]` headers, `key = value` lines (spaces around both
            trimmed), comments from `#` (anywhere, as boost::program_options, which OMPL.app uses) or a leading `;`.
            Throws arcnav::Error ("label:line: ...") for a line that is neither, or a key before any section. */
        std::vector<IniEntry> parseIni(const std::string &text, const std::string &label);

        /** \brief Whether a configuration path names an OMPL.app configuration (it ends in ".cfg"). */
        bool isOmplAppConfigPath(const std::string &path);

        /** \brief OMPL.app's planner keys ([planner] section) -> the runner's planner names. `bitstar2` is 2BIT*
            (BITstar2-mixed, or BITstar2-adaptive with `bitstar2.connection_strategy=adaptive`). */
        const std::map<std::string, std::string> &omplAppPlannerKeys();

        /** \brief Parses and validates an OMPL.app configuration into a set with one se3_mesh or se2_mesh problem.
            Planner keys that no OMPL planner has are skipped with a warning in ProblemSet::warnings. `label`
            names the file in messages ("label:line: [section] key: what; expected ..."), `baseDir` resolves the
            mesh paths and `output`. Mesh files must exist; their content is read when the problem is built.
            Planner parameters are checked when the planners are made (makeSetPlanner(), also by --check): making a
            planner here would start OMPL's RNG before the runner seeds it. */
        ProblemSet parseOmplAppConfig(const std::string &text, const std::string &label, const std::string &baseDir);
    } // namespace benchmark
} // namespace arcnav

#endif // ARCNAV_BENCHMARK_OMPL_APP_CONFIG_
