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

#include "arcnav/common/Image.h"

#include <cmath>
#include <csetjmp>
#include <cstdio>
#include <memory>

#include <png.h>

#include "arcnav/common/Error.h"

namespace arcnav
{
    RgbImage::RgbImage(int width, int height, std::uint8_t r, std::uint8_t g, std::uint8_t b)
        : width_(width), height_(height), data_(std::size_t(std::max(width, 0)) * std::max(height, 0) * 3)
    {
        for (std::size_t i = 0; i < data_.size(); i += 3)
        {
            data_[i] = r;
            data_[i + 1] = g;
            data_[i + 2] = b;
        }
    }

    void RgbImage::set(int x, int y, std::uint8_t r, std::uint8_t g, std::uint8_t b)
    {
        if (x < 0 || y < 0 || x >= width_ || y >= height_)
            return;
        const std::size_t i = (std::size_t(y) * width_ + x) * 3;
        data_[i] = r;
        data_[i + 1] = g;
        data_[i + 2] = b;
    }

    void RgbImage::line(double x0, double y0, double x1, double y1, std::uint8_t r, std::uint8_t g, std::uint8_t b,
                        int thickness)
    {
        const double length = std::hypot(x1 - x0, y1 - y0);
        const int n = std::max(1, int(std::ceil(length * 2)));
        for (int i = 0; i <= n; ++i)
        {
            const double t = double(i) / n;
            if (thickness <= 1)
                set(int(std::lround(x0 + t * (x1 - x0))), int(std::lround(y0 + t * (y1 - y0))), r, g, b);
            else
                disc(x0 + t * (x1 - x0), y0 + t * (y1 - y0), 0.5 * thickness, r, g, b);
        }
    }

    void RgbImage::disc(double x, double y, double radius, std::uint8_t r, std::uint8_t g, std::uint8_t b)
    {
        const int R = int(std::ceil(radius));
        for (int dy = -R; dy <= R; ++dy)
            for (int dx = -R; dx <= R; ++dx)
                if (dx * dx + dy * dy <= radius * radius + 0.25)
                    set(int(std::lround(x)) + dx, int(std::lround(y)) + dy, r, g, b);
    }

    namespace
    {
        /** \brief Closes a C file. */
        struct FileCloser
        {
            /** \brief Closes \e f unless it is null. */
            void operator()(std::FILE *f) const
            {
                if (f != nullptr)
                    std::fclose(f);
            }
        };
        /** \brief A C file, closed when it goes. */
        using File = std::unique_ptr<std::FILE, FileCloser>;

        /** \brief libpng's error handler: jumps back only (libpng's default prints to stderr); the caller throws
            arcnav::Error. */
        void pngError(png_structp png, png_const_charp)
        {
            png_longjmp(png, 1);
        }
        /** \brief libpng's warning handler: silent. */
        void pngWarning(png_structp, png_const_charp)
        {
        }

        /** \brief The one PNG writer: \e height rows of \e rowBytes from \e data, of \e bitDepth and \e colourType
            (16-bit values little-endian in memory). Throws arcnav::Error naming \e path on failure. */
        void writeRows(const std::string &path, int width, int height, int bitDepth, int colourType,
                       const std::uint8_t *data, std::size_t rowBytes)
        {
            File f(std::fopen(path.c_str(), "wb"));
            if (!f)
                throw Error(path, "file", "cannot create the PNG file");
            png_structp png = png_create_write_struct(PNG_LIBPNG_VER_STRING, nullptr, pngError, pngWarning);
            png_infop info = png != nullptr ? png_create_info_struct(png) : nullptr;
            if (png == nullptr || info == nullptr)
            {
                png_destroy_write_struct(&png, &info);
                throw Error(path, "png", "libpng could not start writing");
            }
            if (setjmp(png_jmpbuf(png)))
            {
                png_destroy_write_struct(&png, &info);
                throw Error(path, "png", "libpng failed while writing");
            }
            png_init_io(png, f.get());
            png_set_IHDR(png, info, width, height, bitDepth, colourType, PNG_INTERLACE_NONE,
                         PNG_COMPRESSION_TYPE_DEFAULT, PNG_FILTER_TYPE_DEFAULT);
            png_write_info(png, info);
            if (bitDepth == 16)
                png_set_swap(png); // our 16-bit rows are little-endian in memory, PNG is big-endian
            for (int y = 0; y < height; ++y)
                png_write_row(png, const_cast<png_bytep>(data + std::size_t(y) * rowBytes));
            png_write_end(png, nullptr);
            png_destroy_write_struct(&png, &info);
        }

        /** \brief Throws arcnav::Error naming \e path unless \e image has width x height pixels, at least one. */
        template <typename Pixel>
        void checkSize(const std::string &path, const GrayImage<Pixel> &image)
        {
            if (image.width <= 0 || image.height <= 0 || image.pixels.size() != std::size_t(image.width) * image.height)
                throw Error(path, "image size", "expected width x height pixels");
        }
    } // namespace

    void writePng(const std::string &path, const RgbImage &image)
    {
        if (image.width() <= 0 || image.height() <= 0)
            throw Error(path, "image size", "expected a picture of at least 1 x 1 pixels");
        writeRows(path, image.width(), image.height(), 8, PNG_COLOR_TYPE_RGB, image.data().data(),
                  std::size_t(image.width()) * 3);
    }

    void writePng(const std::string &path, const Gray8Image &image)
    {
        checkSize(path, image);
        writeRows(path, image.width, image.height, 8, PNG_COLOR_TYPE_GRAY, image.pixels.data(),
                  std::size_t(image.width));
    }

    void writePng(const std::string &path, const Gray16Image &image)
    {
        checkSize(path, image);
        writeRows(path, image.width, image.height, 16, PNG_COLOR_TYPE_GRAY,
                  reinterpret_cast<const std::uint8_t *>(image.pixels.data()), std::size_t(image.width) * 2);
    }

    Gray16Image readPng16(const std::string &path)
    {
        File f(std::fopen(path.c_str(), "rb"));
        if (!f)
            throw Error(path, "file", "cannot open (missing or unreadable)");
        png_byte signature[8] = {0};
        if (std::fread(signature, 1, 8, f.get()) != 8 || png_sig_cmp(signature, 0, 8) != 0)
            throw Error(path, "signature", "expected a PNG file");
        png_structp png = png_create_read_struct(PNG_LIBPNG_VER_STRING, nullptr, pngError, pngWarning);
        png_infop info = png != nullptr ? png_create_info_struct(png) : nullptr;
        if (png == nullptr || info == nullptr)
        {
            png_destroy_read_struct(&png, &info, nullptr);
            throw Error(path, "png", "libpng could not start reading");
        }
        Gray16Image image;
        if (setjmp(png_jmpbuf(png)))
        {
            png_destroy_read_struct(&png, &info, nullptr);
            throw Error(path, "png data", "expected a complete, valid PNG (the file is truncated or corrupt)");
        }
        png_init_io(png, f.get());
        png_set_sig_bytes(png, 8);
        png_read_info(png, info);
        const int bitDepth = png_get_bit_depth(png, info);
        const int colourType = png_get_color_type(png, info);
        if (bitDepth != 16 || colourType != PNG_COLOR_TYPE_GRAY)
        {
            png_destroy_read_struct(&png, &info, nullptr);
            throw Error(path, "pixel format", "expected a 16-bit single-channel (grey) PNG depth image");
        }
        image.width = int(png_get_image_width(png, info));
        image.height = int(png_get_image_height(png, info));
        png_set_swap(png);
        image.pixels.resize(std::size_t(image.width) * image.height);
        for (int y = 0; y < image.height; ++y)
            png_read_row(png, reinterpret_cast<png_bytep>(image.pixels.data() + std::size_t(y) * image.width), nullptr);
        png_read_end(png, nullptr);
        png_destroy_read_struct(&png, &info, nullptr);
        return image;
    }
} // namespace arcnav
