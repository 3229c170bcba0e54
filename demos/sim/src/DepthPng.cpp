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

#include <png.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <memory>
#include <stdexcept>
#include <vector>

namespace arcnav
{
    namespace sim
    {
        namespace
        {
            /** libpng reports errors by longjmp: keep that in a function with nothing to clobber. */
            bool writeRows(FILE *file, int width, int height, int bitDepth, const unsigned char *rows,
                           std::size_t rowBytes)
            {
                png_structp png = png_create_write_struct(PNG_LIBPNG_VER_STRING, nullptr, nullptr, nullptr);
                png_infop info = png ? png_create_info_struct(png) : nullptr;
                if (!png || !info)
                {
                    png_destroy_write_struct(&png, &info);
                    return false;
                }
                if (setjmp(png_jmpbuf(png)))
                {
                    png_destroy_write_struct(&png, &info);
                    return false;
                }
                png_init_io(png, file);
                png_set_IHDR(png, info, width, height, bitDepth, PNG_COLOR_TYPE_GRAY, PNG_INTERLACE_NONE,
                             PNG_COMPRESSION_TYPE_DEFAULT, PNG_FILTER_TYPE_DEFAULT);
                png_write_info(png, info);
                for (int v = 0; v < height; ++v)
                    png_write_row(png, const_cast<unsigned char *>(rows + static_cast<std::size_t>(v) * rowBytes));
                png_write_end(png, nullptr);
                png_destroy_write_struct(&png, &info);
                return true;
            }
        } // namespace

        void writeDepthPng(const std::string &path, const DepthImage &image, DepthPngFormat format, double maxRange)
        {
            std::unique_ptr<FILE, int (*)(FILE *)> file(std::fopen(path.c_str(), "wb"), &std::fclose);
            if (!file)
                throw std::runtime_error(path + ": cannot open for writing (depth PNG)");
            const bool sixteen = format == DepthPngFormat::Millimetres16;
            const std::size_t bytesPerPixel = sixteen ? 2 : 1;
            const std::size_t rowBytes = static_cast<std::size_t>(image.width) * bytesPerPixel;
            std::vector<unsigned char> rows(rowBytes * image.height);
            for (int v = 0; v < image.height; ++v)
                for (int u = 0; u < image.width; ++u)
                {
                    const float d = image.at(u, v);
                    const bool valid = std::isfinite(d) && d > 0.0f;
                    unsigned char *px = &rows[static_cast<std::size_t>(v) * rowBytes + u * bytesPerPixel];
                    if (sixteen)
                    {
                        const long mm = valid ? std::lround(std::min(65535.0, 1000.0 * d)) : 0;
                        px[0] = static_cast<unsigned char>(mm >> 8); // PNG is big-endian
                        px[1] = static_cast<unsigned char>(mm & 0xff);
                    }
                    else
                    {
                        // Near is bright; valid returns never go fully black, so "no return" stays distinguishable.
                        const double shade = valid ? 255.0 * (1.0 - std::min(1.0, d / maxRange)) : 0.0;
                        px[0] = static_cast<unsigned char>(std::max(valid ? 20.0 : 0.0, shade));
                    }
                }
            if (!writeRows(file.get(), image.width, image.height, sixteen ? 16 : 8, rows.data(), rowBytes))
                throw std::runtime_error(path + ": libpng failed while writing (depth PNG)");
        }
    } // namespace sim
} // namespace arcnav
