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

#ifndef ARCNAV_COMMON_IMAGE_
#define ARCNAV_COMMON_IMAGE_

#include <cstdint>
#include <string>
#include <vector>

namespace arcnav
{
    /** \brief The one depth image of ARC Nav: metres along the optical axis (z), row-major, row 0 at the top. No
        return is 0 or non-finite: the simulator writes +inf when nothing is within its maximum range and -inf when
        the surface is closer than its minimum range (REP 117), a 16-bit depth file reads 0. */
    struct DepthImage
    {
        /** \brief Width in pixels. */
        int width{0};
        /** \brief Height in pixels. */
        int height{0};
        /** \brief When it was taken (s; 0 when not known, as for a file). */
        double time{0.0};
        /** \brief Depth along the optical axis (m), width * height values. */
        std::vector<float> metres;

        /** \brief Depth at column \e u, row \e v. */
        float at(int u, int v) const
        {
            return metres[std::size_t(v) * width + u];
        }
    };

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
        /** \brief Width in pixels. */
        int width_;
        /** \brief Height in pixels. */
        int height_;
        /** \brief The pixels, RGB interleaved, row-major from the top. */
        std::vector<std::uint8_t> data_;
    };

    /** \brief A single-channel picture of \e Pixel values (8- or 16-bit grey), row-major from the top. */
    template <typename Pixel>
    struct GrayImage
    {
        /** \brief Width in pixels. */
        int width{0};
        /** \brief Height in pixels. */
        int height{0};
        /** \brief Pixel values, width * height of them. */
        std::vector<Pixel> pixels;
    };

    /** \brief An 8-bit grey picture (depth previews). */
    using Gray8Image = GrayImage<std::uint8_t>;

    /** \brief A 16-bit grey picture (depth images in millimetres). */
    using Gray16Image = GrayImage<std::uint16_t>;

    /** \brief Write \e image as an 8-bit RGB PNG. Throws arcnav::Error naming the file on failure. */
    void writePng(const std::string &path, const RgbImage &image);

    /** \brief Write \e image as an 8-bit grey PNG. Throws arcnav::Error naming the file on failure. */
    void writePng(const std::string &path, const Gray8Image &image);

    /** \brief Write \e image as a 16-bit grey PNG. Throws arcnav::Error naming the file on failure. */
    void writePng(const std::string &path, const Gray16Image &image);

    /** \brief Read a single-channel 16-bit PNG. Throws arcnav::Error naming the file if it is missing, not a PNG,
        truncated, or not 16-bit grey. */
    Gray16Image readPng16(const std::string &path);
} // namespace arcnav

#endif
