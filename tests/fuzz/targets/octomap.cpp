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

// OctoMap maps as `arcnav` and the map problems read them: loadMap (the project's checks of the header, then
// OctoMap's reader). The first byte picks the format: .bt (binary) or .ot (full).
#include "FuzzSupport.h"

#include <octomap/OcTree.h>

#include "arcnav/mapping/MapIO.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t *data, std::size_t size)
{
    const char *extension = arcnav_fuzz::choose(data, size, 2) == 0 ? ".bt" : ".ot";
    const std::string path = arcnav_fuzz::writeInput(data, size, extension);
    arcnav_fuzz::refusedOrRead(
        [&]
        {
            const auto tree = arcnav::loadMap(path);
            arcnav_fuzz::check(tree != nullptr, "loadMap returns a tree or throws");
            arcnav_fuzz::check(tree->getResolution() > 0.0, "a loaded map has a positive resolution");
            // What `arcnav info` does next with a map.
            const arcnav::MapInfo info = arcnav::mapInfo(*tree);
            arcnav_fuzz::check(info.leaves == tree->getNumLeafNodes(), "mapInfo counts the leaves");
        });
    return 0;
}
