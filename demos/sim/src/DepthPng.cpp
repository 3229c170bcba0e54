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

#include "arcnav/sim/DepthPng.h"

#include <algorithm>
#include <cmath>

#include "arcnav/common/Image.h"

namespace arcnav
{
    namespace sim
    {
        void writeDepthPng(const std::string &path, const DepthImage &image, DepthPngFormat format, double maxRange)
        {
            const std::size_t n = static_cast<std::size_t>(image.width) * image.height;
            if (format == DepthPngFormat::Millimetres16)
            {
                Gray16Image mm{image.width, image.height, std::vector<std::uint16_t>(n, 0)};
                for (std::size_t i = 0; i < n; ++i)
                {
                    const float d = image.metres[i];
                    if (std::isfinite(d) && d > 0.0f)
                        mm.pixels[i] = static_cast<std::uint16_t>(std::lround(std::min(65535.0, 1000.0 * d)));
                }
                writePng(path, mm);
                return;
            }
            Gray8Image preview{image.width, image.height, std::vector<std::uint8_t>(n, 0)};
            for (std::size_t i = 0; i < n; ++i)
            {
                const float d = image.metres[i];
                // Near is bright; valid returns never go fully black, so "no return" stays distinguishable.
                if (std::isfinite(d) && d > 0.0f)
                    preview.pixels[i] =
                        static_cast<std::uint8_t>(std::max(20.0, 255.0 * (1.0 - std::min(1.0, d / maxRange))));
            }
            writePng(path, preview);
        }
    } // namespace sim
} // namespace arcnav
