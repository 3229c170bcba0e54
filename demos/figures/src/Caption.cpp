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

#include "arcnav/figures/Caption.h"

#include <cairo.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <memory>
#include <sstream>
#include <stdexcept>

namespace arcnav
{
    namespace figures
    {
        namespace
        {
            using Surface = std::unique_ptr<cairo_surface_t, decltype(&cairo_surface_destroy)>;
            using Context = std::unique_ptr<cairo_t, decltype(&cairo_destroy)>;

            constexpr int rowHeight = 20, margin = 10;

            double textWidth(cairo_t *cr, const std::string &text)
            {
                cairo_text_extents_t e;
                cairo_text_extents(cr, text.c_str(), &e);
                return e.x_advance;
            }

            /** \e text broken into lines no wider than \e width at the current font. */
            std::vector<std::string> wrap(cairo_t *cr, const std::string &text, double width)
            {
                std::vector<std::string> lines;
                std::istringstream words(text);
                std::string word, line;
                while (words >> word)
                {
                    const std::string longer = line.empty() ? word : line + " " + word;
                    if (!line.empty() && textWidth(cr, longer) > width)
                    {
                        lines.push_back(line);
                        line = word;
                    }
                    else
                        line = longer;
                }
                if (!line.empty())
                    lines.push_back(line);
                return lines;
            }

            void colour(cairo_t *cr, const Colour &c)
            {
                cairo_set_source_rgb(cr, c.r / 255.0, c.g / 255.0, c.b / 255.0);
            }

            void mark(cairo_t *cr, const LegendEntry &e, double x, double y)
            {
                colour(cr, e.colour);
                switch (e.mark)
                {
                    case LegendEntry::Mark::Line:
                        cairo_set_line_width(cr, 3.0);
                        cairo_move_to(cr, x, y);
                        cairo_line_to(cr, x + 22, y);
                        cairo_stroke(cr);
                        break;
                    case LegendEntry::Mark::Area:
                        cairo_rectangle(cr, x + 4, y - 6, 13, 12);
                        cairo_fill_preserve(cr);
                        cairo_set_source_rgb(cr, 0.45, 0.45, 0.45);
                        cairo_set_line_width(cr, 1.0);
                        cairo_stroke(cr);
                        break;
                    case LegendEntry::Mark::Dot:
                        cairo_arc(cr, x + 11, y, 5.0, 0.0, 2 * M_PI);
                        cairo_fill(cr);
                        break;
                }
            }

            /** Lines the legend and notes take in a panel \e width wide. */
            int panelRows(cairo_t *cr, const Caption &c, double width)
            {
                int rows = 0;
                cairo_set_font_size(cr, 12.0);
                for (const auto &e : c.legend)
                    rows += int(std::max<std::size_t>(1, wrap(cr, e.label, width - 34).size()));
                cairo_set_font_size(cr, 11.0);
                for (const auto &n : c.notes)
                    rows += int(std::max<std::size_t>(1, wrap(cr, n, width).size()));
                return rows + (c.notes.empty() ? 0 : 1);
            }

            void scaleBar(cairo_t *cr, int pictureWidth, int bottom, double metresPerPixel)
            {
                const double metres = scaleBarMetres(pictureWidth, metresPerPixel), length = metres / metresPerPixel;
                char text[32];
                std::snprintf(text, sizeof(text), "%g m", metres);
                cairo_set_font_size(cr, 12.0);
                const double x = margin, y = bottom - 12;
                cairo_set_source_rgba(cr, 1, 1, 1, 0.85);
                cairo_rectangle(cr, x - 5, y - 22, std::max(length, textWidth(cr, text)) + 10, 30);
                cairo_fill(cr);
                cairo_set_source_rgb(cr, 0, 0, 0);
                cairo_set_line_width(cr, 3.0);
                cairo_move_to(cr, x, y);
                cairo_line_to(cr, x + length, y);
                cairo_stroke(cr);
                cairo_set_line_width(cr, 1.5);
                for (const double end : {x, x + length})
                {
                    cairo_move_to(cr, end, y - 5);
                    cairo_line_to(cr, end, y + 4);
                }
                cairo_stroke(cr);
                cairo_move_to(cr, x, y - 8);
                cairo_show_text(cr, text);
            }
        } // namespace

        std::vector<LegendEntry> sliceLegend(const SliceOptions &options, const std::string &band)
        {
            auto range = [](double lo, double hi)
            {
                char text[64];
                std::snprintf(text, sizeof(text), "%.2f-%.2f m", lo, hi);
                return std::string(text);
            };
            const std::string cut = range(options.bandMin, options.bandMax);
            const std::string robot =
                options.robotMin < options.robotMax ? range(options.robotMin, options.robotMax) : cut;
            const std::string where = band.empty() ? "" : " " + band;
            return {{"free in the 2D slice" + where + " (" + cut + ")", {255, 255, 255}, LegendEntry::Mark::Area},
                    {"occupied in the slice", {0, 0, 0}, LegendEntry::Mark::Area},
                    {"unknown", {205, 205, 205}, LegendEntry::Mark::Area},
                    {"obstacles the slice misses within the robot's height (" + robot + "): table tops, overhangs",
                     {230, 30, 30},
                     LegendEntry::Mark::Area}};
        }

        double scaleBarMetres(int widthPixels, double metresPerPixel)
        {
            if (!(metresPerPixel > 0.0) || widthPixels <= 0)
                return 0.0;
            const double most = 0.2 * widthPixels * metresPerPixel;
            double best = 0.0;
            for (double decade = std::pow(10.0, std::floor(std::log10(most)) - 1); decade <= most; decade *= 10.0)
                for (const double step : {1.0, 2.0, 5.0})
                    if (step * decade <= most * (1.0 + 1e-12))
                        best = std::max(best, step * decade);
            return best;
        }

        RgbImage annotate(const RgbImage &picture, const Caption &caption)
        {
            const int w = picture.width(), h = picture.height();
            // Measure the panel first, on a scratch surface.
            Surface scratch(cairo_image_surface_create(CAIRO_FORMAT_RGB24, 1, 1), cairo_surface_destroy);
            Context measure(cairo_create(scratch.get()), cairo_destroy);
            cairo_select_font_face(measure.get(), "sans-serif", CAIRO_FONT_SLANT_NORMAL, CAIRO_FONT_WEIGHT_NORMAL);
            const double panel = legendWidth - 2 * margin;
            const int rows = panelRows(measure.get(), caption, panel);
            const int width = w + legendWidth, height = titleHeight + std::max(h, rows * rowHeight + 2 * margin);

            Surface surface(cairo_image_surface_create(CAIRO_FORMAT_RGB24, width, height), cairo_surface_destroy);
            if (cairo_surface_status(surface.get()) != CAIRO_STATUS_SUCCESS)
                throw std::runtime_error("annotate: cairo cannot make a " + std::to_string(width) + " x " +
                                         std::to_string(height) + " picture");
            Context cr(cairo_create(surface.get()), cairo_destroy);
            cairo_t *c = cr.get();
            cairo_set_source_rgb(c, 1, 1, 1);
            cairo_paint(c);
            cairo_surface_flush(surface.get());

            // The picture itself, below the title bar.
            unsigned char *pixels = cairo_image_surface_get_data(surface.get());
            const int stride = cairo_image_surface_get_stride(surface.get());
            const std::vector<std::uint8_t> &src = picture.data();
            for (int y = 0; y < h; ++y)
            {
                auto *row = reinterpret_cast<std::uint32_t *>(pixels + std::size_t(y + titleHeight) * stride);
                for (int x = 0; x < w; ++x)
                {
                    const std::uint8_t *p = &src[(std::size_t(y) * w + x) * 3];
                    row[x] = (std::uint32_t(p[0]) << 16) | (std::uint32_t(p[1]) << 8) | p[2];
                }
            }
            cairo_surface_mark_dirty(surface.get());

            // The title, shrunk until it fits.
            cairo_select_font_face(c, "sans-serif", CAIRO_FONT_SLANT_NORMAL, CAIRO_FONT_WEIGHT_BOLD);
            double size = 15.0;
            cairo_set_font_size(c, size);
            while (size > 8.0 && textWidth(c, caption.title) > width - 2 * margin)
                cairo_set_font_size(c, size -= 0.5);
            cairo_set_source_rgb(c, 0, 0, 0);
            cairo_move_to(c, margin, titleHeight - 10);
            cairo_show_text(c, caption.title.c_str());

            // The legend, then the notes.
            cairo_select_font_face(c, "sans-serif", CAIRO_FONT_SLANT_NORMAL, CAIRO_FONT_WEIGHT_NORMAL);
            const double x0 = w + margin;
            double y = titleHeight + margin + rowHeight / 2.0;
            cairo_set_font_size(c, 12.0);
            for (const auto &e : caption.legend)
            {
                mark(c, e, x0, y - 4);
                cairo_set_source_rgb(c, 0, 0, 0);
                for (const auto &line : wrap(c, e.label, panel - 34))
                {
                    cairo_move_to(c, x0 + 32, y);
                    cairo_show_text(c, line.c_str());
                    y += rowHeight;
                }
                if (e.label.empty())
                    y += rowHeight;
            }
            cairo_set_font_size(c, 11.0);
            y += caption.notes.empty() ? 0 : rowHeight / 2.0;
            cairo_set_source_rgb(c, 0.2, 0.2, 0.2);
            for (const auto &n : caption.notes)
                for (const auto &line : wrap(c, n, panel))
                {
                    cairo_move_to(c, x0, y);
                    cairo_show_text(c, line.c_str());
                    y += rowHeight - 3;
                }

            if (caption.metresPerPixel > 0.0)
                scaleBar(c, w, titleHeight + h, caption.metresPerPixel);
            cairo_surface_flush(surface.get());

            RgbImage out(width, height);
            for (int yy = 0; yy < height; ++yy)
            {
                const auto *row = reinterpret_cast<const std::uint32_t *>(pixels + std::size_t(yy) * stride);
                for (int x = 0; x < width; ++x)
                    out.set(x, yy, std::uint8_t(row[x] >> 16), std::uint8_t(row[x] >> 8), std::uint8_t(row[x]));
            }
            return out;
        }
    } // namespace figures
} // namespace arcnav
