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

#include "arcnav/mapping/PointCloudIO.h"

#include <bzlib.h>
#include <zlib.h>

#include <cmath>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <sstream>

#include "arcnav/common/Error.h"
#include "arcnav/common/File.h"

namespace arcnav
{
    namespace
    {
        bool endsWith(const std::string &s, const std::string &suffix)
        {
            return s.size() >= suffix.size() && s.compare(s.size() - suffix.size(), suffix.size(), suffix) == 0;
        }

        std::string lowerExtension(const std::string &path)
        {
            std::string p = path;
            for (auto &c : p)
                c = char(std::tolower(static_cast<unsigned char>(c)));
            for (const char *z : {".gz", ".bz2"})
                if (endsWith(p, z))
                    p = p.substr(0, p.size() - std::strlen(z));
            const auto dot = p.rfind('.');
            const auto slash = p.rfind('/');
            if (dot == std::string::npos || (slash != std::string::npos && dot < slash))
                return "";
            return p.substr(dot);
        }

        std::string gunzip(const std::string &path, const std::string &data)
        {
            z_stream zs{};
            if (inflateInit2(&zs, 15 + 32) != Z_OK)
                throw Error(path, "gzip", "zlib could not start");
            zs.next_in = reinterpret_cast<Bytef *>(const_cast<char *>(data.data()));
            zs.avail_in = uInt(data.size());
            std::string out;
            char buffer[1 << 16];
            int rc;
            do
            {
                zs.next_out = reinterpret_cast<Bytef *>(buffer);
                zs.avail_out = sizeof(buffer);
                rc = inflate(&zs, Z_NO_FLUSH);
                if (rc != Z_OK && rc != Z_STREAM_END)
                {
                    inflateEnd(&zs);
                    throw Error(path, "gzip data", "expected complete gzip data (corrupt or truncated)");
                }
                out.append(buffer, sizeof(buffer) - zs.avail_out);
            } while (rc != Z_STREAM_END && (zs.avail_in > 0 || zs.avail_out == 0));
            inflateEnd(&zs);
            if (rc != Z_STREAM_END)
                throw Error(path, "gzip data", "expected complete gzip data (the file is truncated)");
            return out;
        }

        std::string bunzip(const std::string &path, const std::string &data)
        {
            bz_stream bz{};
            if (BZ2_bzDecompressInit(&bz, 0, 0) != BZ_OK)
                throw Error(path, "bzip2", "libbz2 could not start");
            bz.next_in = const_cast<char *>(data.data());
            bz.avail_in = static_cast<unsigned int>(data.size());
            std::string out;
            char buffer[1 << 16];
            int rc;
            do
            {
                bz.next_out = buffer;
                bz.avail_out = sizeof(buffer);
                rc = BZ2_bzDecompress(&bz);
                if (rc != BZ_OK && rc != BZ_STREAM_END)
                {
                    BZ2_bzDecompressEnd(&bz);
                    throw Error(path, "bzip2 data", "expected complete bzip2 data (corrupt or not bzip2)");
                }
                out.append(buffer, sizeof(buffer) - bz.avail_out);
            } while (rc != BZ_STREAM_END && (bz.avail_in > 0 || bz.avail_out == 0));
            BZ2_bzDecompressEnd(&bz);
            if (rc != BZ_STREAM_END)
                throw Error(path, "bzip2 data", "expected complete bzip2 data (the file is truncated)");
            return out;
        }

        // A cursor over text that parses numbers without copying.
        class TextCursor
        {
        public:
            TextCursor(const std::string &text, std::size_t pos) : text_(text), pos_(pos)
            {
            }
            bool atEnd() const
            {
                return pos_ >= text_.size();
            }
            std::size_t line() const
            {
                return line_;
            }
            // Reads one line's numbers into values; returns false at the end of text.
            bool nextLine(std::vector<double> &values)
            {
                values.clear();
                lineBad_ = false;
                if (atEnd())
                    return false;
                std::size_t end = text_.find('\n', pos_);
                if (end == std::string::npos)
                    end = text_.size();
                const char *p = text_.data() + pos_;
                const char *e = text_.data() + end;
                while (p < e)
                {
                    while (p < e && (*p == ' ' || *p == '\t' || *p == '\r' || *p == ','))
                        ++p;
                    if (p >= e || *p == '#')
                        break;
                    char *q = nullptr;
                    const double v = std::strtod(p, &q);
                    if (q == p || q > e)
                    {
                        bad_ = std::string(p, std::min<std::size_t>(e - p, 20));
                        lineBad_ = true;
                        break;
                    }
                    values.push_back(v);
                    p = q;
                }
                pos_ = end + 1;
                ++line_;
                return true;
            }
            const std::string &bad() const
            {
                return bad_;
            }
            bool lineBad() const
            {
                return lineBad_;
            }

        private:
            const std::string &text_;
            std::size_t pos_;
            std::size_t line_{0};
            std::string bad_;
            bool lineBad_{false};
        };

        void addPoint(PointCloud &out, double x, double y, double z)
        {
            if (std::isfinite(x) && std::isfinite(y) && std::isfinite(z))
                out.emplace_back(x, y, z);
        }

        PointCloud parseXyz(const std::string &path, const std::string &text)
        {
            PointCloud out;
            TextCursor cursor(text, 0);
            std::vector<double> values;
            while (cursor.nextLine(values))
            {
                if (values.empty() && !cursor.lineBad())
                    continue;
                if (cursor.lineBad() || values.size() < 3 || values.size() > 3 + 3)
                    throw Error(path, "line " + std::to_string(cursor.line()),
                                "expected 'x y z' (three numbers, metres)" +
                                    (cursor.bad().empty() ? std::string() : ", got '" + cursor.bad() + "'"));
                addPoint(out, values[0], values[1], values[2]);
            }
            return out;
        }

        struct Header
        {
            std::vector<std::string> lines;
            std::size_t dataStart{0};
        };

        // Header lines up to and including the line that starts with endToken.
        Header readHeader(const std::string &path, const std::string &text, const std::string &endToken)
        {
            Header h;
            std::size_t pos = 0;
            while (pos < text.size() && h.lines.size() < 10000)
            {
                std::size_t end = text.find('\n', pos);
                if (end == std::string::npos)
                    throw Error(path, "header", "expected a header ending with '" + endToken + "' (file truncated)");
                std::string line = text.substr(pos, end - pos);
                if (!line.empty() && line.back() == '\r')
                    line.pop_back();
                h.lines.push_back(line);
                pos = end + 1;
                if (line.compare(0, endToken.size(), endToken) == 0)
                {
                    h.dataStart = pos;
                    return h;
                }
            }
            throw Error(path, "header", "expected a header ending with '" + endToken + "'");
        }

        std::size_t typeSize(const std::string &t)
        {
            if (t == "char" || t == "uchar" || t == "int8" || t == "uint8")
                return 1;
            if (t == "short" || t == "ushort" || t == "int16" || t == "uint16")
                return 2;
            if (t == "int" || t == "uint" || t == "int32" || t == "uint32" || t == "float" || t == "float32")
                return 4;
            if (t == "double" || t == "float64")
                return 8;
            return 0;
        }

        double readBinary(const char *p, const std::string &t)
        {
            if (t == "float" || t == "float32")
            {
                float v;
                std::memcpy(&v, p, 4);
                return v;
            }
            if (t == "double" || t == "float64")
            {
                double v;
                std::memcpy(&v, p, 8);
                return v;
            }
            if (t == "int" || t == "int32")
            {
                std::int32_t v;
                std::memcpy(&v, p, 4);
                return v;
            }
            if (t == "uint" || t == "uint32")
            {
                std::uint32_t v;
                std::memcpy(&v, p, 4);
                return v;
            }
            if (t == "short" || t == "int16")
            {
                std::int16_t v;
                std::memcpy(&v, p, 2);
                return v;
            }
            if (t == "ushort" || t == "uint16")
            {
                std::uint16_t v;
                std::memcpy(&v, p, 2);
                return v;
            }
            if (t == "char" || t == "int8")
                return static_cast<std::int8_t>(*p);
            return static_cast<std::uint8_t>(*p);
        }

        PointCloud parsePly(const std::string &path, const std::string &text)
        {
            if (text.compare(0, 3, "ply") != 0)
                throw Error(path, "magic", "expected a PLY file starting with 'ply'");
            const Header h = readHeader(path, text, "end_header");
            std::string format;
            long long vertices = -1;
            bool inVertex = false, vertexSeen = false, otherBefore = false;
            std::vector<std::pair<std::string, std::string>> props; // (name, type)
            for (const auto &line : h.lines)
            {
                std::istringstream ls(line);
                std::string word;
                ls >> word;
                if (word == "format")
                    ls >> format;
                else if (word == "element")
                {
                    std::string name;
                    long long n = -1;
                    ls >> name >> n;
                    inVertex = name == "vertex";
                    if (inVertex)
                    {
                        vertices = n;
                        vertexSeen = true;
                    }
                    else if (!vertexSeen)
                        otherBefore = true;
                }
                else if (word == "property" && inVertex)
                {
                    std::string type, name;
                    ls >> type;
                    if (type == "list")
                        throw Error(path, "vertex property", "expected scalar vertex properties, got a list");
                    ls >> name;
                    if (typeSize(type) == 0)
                        throw Error(path, "vertex property " + name, "expected a PLY scalar type, got '" + type + "'");
                    props.emplace_back(name, type);
                }
            }
            if (vertices < 0)
                throw Error(path, "element vertex", "expected 'element vertex N' in the header");
            if (otherBefore)
                throw Error(path, "element order", "expected the vertex element first");
            int ix = -1, iy = -1, iz = -1;
            for (int i = 0; i < int(props.size()); ++i)
            {
                if (props[i].first == "x")
                    ix = i;
                if (props[i].first == "y")
                    iy = i;
                if (props[i].first == "z")
                    iz = i;
            }
            if (ix < 0 || iy < 0 || iz < 0)
                throw Error(path, "vertex properties", "expected properties x, y and z");
            PointCloud out;
            out.reserve(std::size_t(std::min<long long>(vertices, 1 << 24)));
            if (format == "ascii")
            {
                TextCursor cursor(text, h.dataStart);
                std::vector<double> values;
                for (long long v = 0; v < vertices; ++v)
                {
                    if (!cursor.nextLine(values) || cursor.lineBad() || values.size() != props.size())
                        throw Error(path, "vertex " + std::to_string(v),
                                    "expected " + std::to_string(props.size()) + " numbers per vertex line (" +
                                        std::to_string(vertices) + " vertices; file truncated or malformed)");
                    addPoint(out, values[ix], values[iy], values[iz]);
                }
            }
            else if (format == "binary_little_endian")
            {
                std::vector<std::size_t> offset(props.size());
                std::size_t stride = 0;
                for (std::size_t i = 0; i < props.size(); ++i)
                {
                    offset[i] = stride;
                    stride += typeSize(props[i].second);
                }
                if (text.size() < h.dataStart || (text.size() - h.dataStart) / stride < std::size_t(vertices))
                    throw Error(path, "vertex data",
                                "expected " + std::to_string(vertices) + " vertices of " + std::to_string(stride) +
                                    " bytes (file truncated)");
                const char *base = text.data() + h.dataStart;
                for (long long v = 0; v < vertices; ++v)
                {
                    const char *p = base + std::size_t(v) * stride;
                    addPoint(out, readBinary(p + offset[ix], props[ix].second),
                             readBinary(p + offset[iy], props[iy].second),
                             readBinary(p + offset[iz], props[iz].second));
                }
            }
            else
                throw Error(path, "format", "expected ascii or binary_little_endian, got '" + format + "'");
            return out;
        }

        PointCloud parsePcd(const std::string &path, const std::string &text)
        {
            const Header h = readHeader(path, text, "DATA");
            std::vector<std::string> fields, types;
            std::vector<std::size_t> sizes, counts;
            long long points = -1;
            std::string data;
            // A SIZE is 1, 2, 4 or 8 bytes; a COUNT at least 1 (and, here, at most a million values per field).
            auto whole = [&](const std::string &item, const std::string &key, std::size_t most) -> std::size_t
            {
                char *end = nullptr;
                const long long v = std::strtoll(item.c_str(), &end, 10);
                if (end == item.c_str() || *end != '\0' || v < 1 || v > static_cast<long long>(most) ||
                    (key == "SIZE" && v != 1 && v != 2 && v != 4 && v != 8))
                    throw Error(path, key,
                                key == "SIZE" ? "expected sizes of 1, 2, 4 or 8 bytes"
                                              : "expected counts from 1 to 1000000",
                                "'" + item + "'");
                return std::size_t(v);
            };
            for (const auto &line : h.lines)
            {
                std::istringstream ls(line);
                std::string word, item;
                ls >> word;
                if (word == "FIELDS")
                    while (ls >> item)
                        fields.push_back(item);
                else if (word == "SIZE")
                    while (ls >> item)
                        sizes.push_back(whole(item, "SIZE", 8));
                else if (word == "TYPE")
                    while (ls >> item)
                        types.push_back(item);
                else if (word == "COUNT")
                    while (ls >> item)
                        counts.push_back(whole(item, "COUNT", 1000000));
                else if (word == "POINTS")
                    ls >> points;
                else if (word == "DATA")
                    ls >> data;
            }
            if (fields.empty() || sizes.size() != fields.size() || types.size() != fields.size())
                throw Error(path, "FIELDS/SIZE/TYPE", "expected one SIZE and TYPE per field");
            if (counts.empty())
                counts.assign(fields.size(), 1);
            if (counts.size() != fields.size())
                throw Error(path, "COUNT", "expected one COUNT per field");
            if (points < 0)
                throw Error(path, "POINTS", "expected 'POINTS N' in the header");
            int ix = -1, iy = -1, iz = -1;
            for (int i = 0; i < int(fields.size()); ++i)
            {
                if (fields[i] == "x")
                    ix = i;
                if (fields[i] == "y")
                    iy = i;
                if (fields[i] == "z")
                    iz = i;
            }
            if (ix < 0 || iy < 0 || iz < 0)
                throw Error(path, "FIELDS", "expected fields x, y and z");
            for (const int i : {ix, iy, iz})
                if (counts[i] != 1)
                    throw Error(path, "COUNT of " + fields[i], "expected 1", std::to_string(counts[i]));
            PointCloud out;
            if (data == "ascii")
            {
                std::size_t perLine = 0;
                std::vector<std::size_t> column(fields.size());
                for (std::size_t i = 0; i < fields.size(); ++i)
                {
                    column[i] = perLine;
                    perLine += counts[i];
                }
                TextCursor cursor(text, h.dataStart);
                std::vector<double> values;
                for (long long v = 0; v < points; ++v)
                {
                    if (!cursor.nextLine(values) || cursor.lineBad() || values.size() != perLine)
                        throw Error(path, "point " + std::to_string(v),
                                    "expected " + std::to_string(perLine) + " numbers per line (" +
                                        std::to_string(points) + " points; file truncated or malformed)");
                    addPoint(out, values[column[ix]], values[column[iy]], values[column[iz]]);
                }
            }
            else if (data == "binary")
            {
                std::vector<std::size_t> offset(fields.size());
                std::size_t stride = 0;
                for (std::size_t i = 0; i < fields.size(); ++i)
                {
                    offset[i] = stride;
                    stride += sizes[i] * counts[i];
                }
                auto typeName = [&](int i) -> std::string
                {
                    const std::string &t = types[i];
                    const std::size_t s = sizes[i];
                    if (t == "F" && s == 4)
                        return "float";
                    if (t == "F" && s == 8)
                        return "double";
                    throw Error(path, "TYPE of " + fields[i], "expected F with SIZE 4 or 8 for x, y, z");
                };
                const std::string tx = typeName(ix), ty = typeName(iy), tz = typeName(iz);
                if (stride == 0 || (text.size() - h.dataStart) / stride < std::size_t(points))
                    throw Error(path, "binary data",
                                "expected " + std::to_string(points) + " points of " + std::to_string(stride) +
                                    " bytes (file truncated)");
                const char *base = text.data() + h.dataStart;
                for (long long v = 0; v < points; ++v)
                {
                    const char *p = base + std::size_t(v) * stride;
                    addPoint(out, readBinary(p + offset[ix], tx), readBinary(p + offset[iy], ty),
                             readBinary(p + offset[iz], tz));
                }
            }
            else
                throw Error(path, "DATA",
                            "expected ascii or binary (binary_compressed is not supported), got '" + data + "'");
            return out;
        }
    } // namespace

    std::string readFileMaybeCompressed(const std::string &path)
    {
        std::string data = readFile(path);
        std::string lower = path;
        for (auto &c : lower)
            c = char(std::tolower(static_cast<unsigned char>(c)));
        if (endsWith(lower, ".gz"))
            return gunzip(path, data);
        if (endsWith(lower, ".bz2"))
            return bunzip(path, data);
        return data;
    }

    PointCloud loadPointCloud(const std::string &path)
    {
        const std::string text = readFileMaybeCompressed(path);
        const std::string ext = lowerExtension(path);
        if (ext == ".ply")
            return parsePly(path, text);
        if (ext == ".pcd")
            return parsePcd(path, text);
        if (text.find('\0') != std::string::npos)
            throw Error(path, "format", "expected text with 'x y z' a line (found binary data); use .ply or .pcd");
        return parseXyz(path, text);
    }

    void savePointCloud(const std::string &path, const PointCloud &points)
    {
        std::ofstream out(path, std::ios::binary);
        if (!out)
            throw Error(path, "file", "cannot create the point cloud file");
        const std::string ext = lowerExtension(path);
        if (ext == ".ply")
        {
            out << "ply\nformat binary_little_endian 1.0\nelement vertex " << points.size()
                << "\nproperty float x\nproperty float y\nproperty float z\nend_header\n";
            for (const auto &p : points)
            {
                const float v[3] = {float(p.x()), float(p.y()), float(p.z())};
                out.write(reinterpret_cast<const char *>(v), sizeof(v));
            }
        }
        else if (ext == ".pcd")
        {
            out << "# .PCD v0.7 - Point Cloud Data file format\nVERSION 0.7\nFIELDS x y z\nSIZE 4 4 4\nTYPE F F F\n"
                   "COUNT 1 1 1\nWIDTH "
                << points.size() << "\nHEIGHT 1\nVIEWPOINT 0 0 0 1 0 0 0\nPOINTS " << points.size() << "\nDATA ascii\n";
            for (const auto &p : points)
                out << p.x() << ' ' << p.y() << ' ' << p.z() << '\n';
        }
        else
        {
            out.precision(9);
            for (const auto &p : points)
                out << p.x() << ' ' << p.y() << ' ' << p.z() << '\n';
        }
        if (!out)
            throw Error(path, "file", "could not write all points");
    }
} // namespace arcnav
