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

#ifndef ARCNAV_FIGURES_CAPTION_
#define ARCNAV_FIGURES_CAPTION_

#include <cstdint>
#include <string>
#include <vector>

#include "arcnav/common/Image.h"
#include "arcnav/mapping/Slice.h"

namespace arcnav
{
    namespace figures
    {
        /** \brief An 8-bit RGB colour. */
        struct Colour
        {
            std::uint8_t r{0}, g{0}, b{0};
        };

        /** \brief One line of a legend: a mark in the colour the picture uses and what it stands for. */
        struct LegendEntry
        {
            enum class Mark
            {
                Line, ///< a path
                Area, ///< filled cells
                Dot   ///< a point
            };
            std::string label;
            Colour colour;
            Mark mark{Mark::Line};
        };

        /** \brief What a picture needs to be read at a glance. */
        struct Caption
        {
            /** \brief What it shows: the world, the robot, the planner. */
            std::string title;
            /** \brief Every colour and line the picture uses. */
            std::vector<LegendEntry> legend;
            /** \brief Metres per pixel of a map picture (a scale bar is drawn in its lower-left corner); <= 0: none. */
            double metresPerPixel{0.0};
            /** \brief Further lines under the legend (axes, units, what the numbers mean). */
            std::vector<std::string> notes;
        };

        /** \brief \e picture with a title bar above it, the legend and the notes in a panel to its right, and, for a
            map picture, a scale bar in metres in its lower-left corner. Throws std::runtime_error if cairo cannot
            draw. */
        RgbImage annotate(const RgbImage &picture, const Caption &caption);

        /** \brief The scale bar's length [m] for a picture \e widthPixels wide at \e metresPerPixel: 1, 2 or 5
            times a power of ten, the longest that fits in a fifth of the width. */
        double scaleBarMetres(int widthPixels, double metresPerPixel);

        /** \brief The legend of renderSlice()'s colours for a slice cut with \e options: free, occupied, unknown,
            and the obstacles within the robot's height that the slice misses; \e band names the band (e.g. "at the
            camera's height"). */
        std::vector<LegendEntry> sliceLegend(const SliceOptions &options, const std::string &band = "");

        /** \brief Height of the title bar and width of the legend panel that annotate() adds [pixels]. */
        constexpr int titleHeight = 30, legendWidth = 300;
    } // namespace figures
} // namespace arcnav

#endif
