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

#ifndef ARCNAV_MAPPING_IMAGE_
#define ARCNAV_MAPPING_IMAGE_

#include <cstdint>
#include <string>
#include <vector>

namespace arcnav
{
    /** \brief An 8-bit RGB picture, row 0 at the top. */
    class RgbImage
    {
    public:
        /** \brief A \e width x \e height picture filled with (r, g, b). */
        RgbImage(int width, int height, std::uint8_t r = 255, std::uint8_t g = 255, std::uint8_t b = 255);

        /** \brief Width in pixels. */
        int width() const
        {
            return width_;
        }
        /** \brief Height in pixels. */
        int height() const
        {
            return height_;
        }
        /** \brief Set pixel (x, y); ignored outside the picture. */
        void set(int x, int y, std::uint8_t r, std::uint8_t g, std::uint8_t b);
        /** \brief A straight line of \e thickness pixels from (x0, y0) to (x1, y1). */
        void line(double x0, double y0, double x1, double y1, std::uint8_t r, std::uint8_t g, std::uint8_t b,
                  int thickness = 1);
        /** \brief A filled disc. */
        void disc(double x, double y, double radius, std::uint8_t r, std::uint8_t g, std::uint8_t b);
        /** \brief The pixels, RGB interleaved, row-major from the top. */
        const std::vector<std::uint8_t> &data() const
        {
            return data_;
        }

    private:
        int width_, height_;
        std::vector<std::uint8_t> data_;
    };

    /** \brief Write \e image as a PNG. Throws arcnav::Error naming the file on failure. */
    void writePng(const std::string &path, const RgbImage &image);

    /** \brief A 16-bit single-channel picture (depth images), row-major from the top. */
    struct Gray16Image
    {
        /** \brief Width in pixels. */
        int width{0};
        /** \brief Height in pixels. */
        int height{0};
        /** \brief Pixel values. */
        std::vector<std::uint16_t> pixels;
    };

    /** \brief Read a single-channel 16-bit PNG. Throws arcnav::Error naming the file if it is missing, not a PNG,
        truncated, or not 16-bit grey. */
    Gray16Image readPng16(const std::string &path);

    /** \brief Write a single-channel 16-bit PNG. */
    void writePng16(const std::string &path, const Gray16Image &image);
} // namespace arcnav

#endif
