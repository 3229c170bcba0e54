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

// Captions: the picture is kept, a title, a legend and a scale bar of the right length are drawn round it.
#include "arcnav/figures/Caption.h"

#include <gtest/gtest.h>

#include <cstdint>

using namespace arcnav;

namespace
{
    bool dark(const RgbImage &image, int x, int y)
    {
        const std::uint8_t *p = &image.data()[(std::size_t(y) * image.width() + x) * 3];
        return p[0] < 100 && p[1] < 100 && p[2] < 100;
    }

    /** Dark pixels in the rectangle [x0, x1) x [y0, y1). */
    int darkIn(const RgbImage &image, int x0, int y0, int x1, int y1)
    {
        int n = 0;
        for (int y = y0; y < y1; ++y)
            for (int x = x0; x < x1; ++x)
                n += dark(image, x, y) ? 1 : 0;
        return n;
    }
} // namespace

TEST(Caption, ScaleBarIsOneTwoOrFiveTimesAPowerOfTenWithinAFifthOfTheWidth)
{
    EXPECT_DOUBLE_EQ(figures::scaleBarMetres(800, 0.0125), 2.0); // 10 m wide
    EXPECT_DOUBLE_EQ(figures::scaleBarMetres(1200, 0.05), 10.0); // 60 m wide: 12 m fit, 10 m taken
    EXPECT_DOUBLE_EQ(figures::scaleBarMetres(500, 0.05), 5.0);
    EXPECT_DOUBLE_EQ(figures::scaleBarMetres(400, 0.001), 0.05);
    EXPECT_DOUBLE_EQ(figures::scaleBarMetres(0, 0.01), 0.0);
    EXPECT_DOUBLE_EQ(figures::scaleBarMetres(100, 0.0), 0.0);
}

TEST(Caption, KeepsThePictureAndDrawsTitleLegendAndScaleBar)
{
    RgbImage picture(400, 300, 255, 255, 255);
    picture.set(10, 10, 0, 200, 0);
    figures::Caption caption;
    caption.title = "lab: a test picture";
    caption.legend = {{"a path", {20, 170, 60}},
                      {"occupied", {0, 0, 0}, figures::LegendEntry::Mark::Area},
                      {"goal", {230, 90, 0}, figures::LegendEntry::Mark::Dot}};
    caption.metresPerPixel = 0.025; // 10 m wide: a 2 m bar of 80 pixels
    caption.notes = {"north up"};
    const RgbImage out = figures::annotate(picture, caption);
    ASSERT_EQ(out.width(), 400 + figures::legendWidth);
    ASSERT_EQ(out.height(), 300 + figures::titleHeight);
    // The picture sits below the title bar, unchanged where nothing is drawn over it.
    const std::uint8_t *p = &out.data()[(std::size_t(10 + figures::titleHeight) * out.width() + 10) * 3];
    EXPECT_EQ(int(p[0]), 0);
    EXPECT_EQ(int(p[1]), 200);
    EXPECT_EQ(int(p[2]), 0);
    EXPECT_EQ(darkIn(out, 100, figures::titleHeight + 100, 300, figures::titleHeight + 200), 0);
    // Text in the title bar and in the legend panel.
    EXPECT_GT(darkIn(out, 0, 0, out.width(), figures::titleHeight), 50);
    EXPECT_GT(darkIn(out, 400, figures::titleHeight, out.width(), out.height()), 100);
    // The scale bar: a dark run 80 pixels long near the picture's lower-left corner.
    const int y = figures::titleHeight + 300 - 12;
    int run = 0, longest = 0;
    for (int x = 0; x < 200; ++x)
    {
        run = dark(out, x, y) ? run + 1 : 0;
        longest = std::max(longest, run);
    }
    EXPECT_NEAR(longest, 80, 3);

    // No scale bar for a plot; a tall legend makes the picture taller.
    caption.metresPerPixel = 0.0;
    caption.legend.assign(40, {"entry", {0, 0, 255}});
    const RgbImage tall = figures::annotate(RgbImage(200, 100), caption);
    EXPECT_GT(tall.height(), 100 + figures::titleHeight + 40 * 15);
    EXPECT_EQ(darkIn(tall, 0, figures::titleHeight, 200, tall.height()), 0);
}
