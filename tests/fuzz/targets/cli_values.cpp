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

// The command line's value parsers, as `arcnav plan` and `arcnav demo` call them on their options: number lists
// (--start, --goal, --intrinsics), bodies (--body), planner names (--planner), spaces, engines, unknown-space
// policies and run ranges. The first byte picks the parser.
#include "FuzzSupport.h"

#include <cmath>
#include <stdexcept>

#include "Commands.h"
#include "PlannerFactory.h"
#include "arcnav/benchmark/Runner.h"
#include "arcnav/nav/Navigator.h"
#include "arcnav/world/Body.h"
#include "arcnav/world/StateSpaces.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t *data, std::size_t size)
{
    const unsigned parser = arcnav_fuzz::choose(data, size, 8);
    const std::string text(reinterpret_cast<const char *>(data), size);
    arcnav_fuzz::refusedOrRead(
        [&]
        {
            switch (parser)
            {
                case 0:
                    for (const double v : arcnav_cli::parseNumbers(text, "--start"))
                        arcnav_fuzz::check(std::isfinite(v), "parsed numbers are finite");
                    break;
                case 1:
                {
                    const arcnav::Body body = arcnav::Body::parse(text, "--body");
                    arcnav_fuzz::check(body.boundingRadius() >= 0.0, "a body has a bounding radius");
                    break;
                }
                case 2:
                    arcnav_cli::validatePlannerName(text);
                    break;
                case 3:
                    arcnav::parseSpaceKind(text, "--space");
                    break;
                case 4:
                    arcnav::parseEngineKind(text, "--engine");
                    break;
                case 5:
                    arcnav::parseUnknownPolicy(text, "--unknown");
                    break;
                case 6:
                    arcnav::nav::parseUnknownSpace(text, "--unknown");
                    break;
                default:
                {
                    unsigned first = 0, last = 0;
                    try
                    {
                        arcnav::benchmark::parseRunRange(text, first, last);
                        arcnav_fuzz::check(first < last, "a run range is A < B");
                    }
                    catch (const std::invalid_argument &)
                    {
                        // parseRunRange's documented refusal.
                    }
                }
            }
        });
    return 0;
}
