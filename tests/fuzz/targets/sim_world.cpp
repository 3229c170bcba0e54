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

// Simulator worlds as `arcnav demo --world FILE` reads them: loadWorld, with mesh entries. The world file lives in
// a folder that holds box.stl and box.obj, so "file: box.stl" entries load a real mesh.
#include "FuzzSupport.h"

#include <cmath>

#include "arcnav/sim/World.h"

namespace
{
    void writeMeshes()
    {
        static const bool written = []
        {
            arcnav_fuzz::writeFile("box.stl", "solid box\n"
                                              "facet normal 0 0 1\nouter loop\nvertex 0 0 1\nvertex 1 0 1\n"
                                              "vertex 0 1 1\nendloop\nendfacet\n"
                                              "facet normal 0 0 1\nouter loop\nvertex 1 0 1\nvertex 1 1 1\n"
                                              "vertex 0 1 1\nendloop\nendfacet\nendsolid box\n");
            arcnav_fuzz::writeFile("box.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nv 0 0 1\nf 1 2 3\nf 1 2 4\nf 1 3 4\n");
            return true;
        }();
        (void)written;
    }
} // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t *data, std::size_t size)
{
    writeMeshes();
    const std::string path = arcnav_fuzz::writeInput(data, size, ".yaml");
    arcnav_fuzz::refusedOrRead(
        [&]
        {
            const arcnav::sim::World world = arcnav::sim::loadWorld(path);
            // What the simulator asks of a world first: its bounds and a clearance.
            const auto bounds = world.bounds();
            arcnav_fuzz::check(!(bounds.first.array() > bounds.second.array()).any(), "bounds are ordered");
            const double c = world.clearance(0.0, 0.0, 0.0, 1.0);
            arcnav_fuzz::check(!std::isnan(c), "a clearance is a number");
        });
    return 0;
}
