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

#include "arcnav/mapping/MapIO.h"

#include <cmath>
#include <cstring>
#include <fstream>
#include <sstream>

#include <octomap/AbstractOcTree.h>

#include "arcnav/common/Error.h"
#include "arcnav/common/File.h"

namespace arcnav
{
    namespace
    {
        std::string extensionOf(const std::string &path)
        {
            const auto dot = path.rfind('.');
            if (dot == std::string::npos || path.find('/', dot) != std::string::npos)
                return "";
            std::string e = path.substr(dot);
            for (auto &c : e)
                c = char(std::tolower(static_cast<unsigned char>(c)));
            return e;
        }

        struct Parsed
        {
            std::string id;
            double resolution{0.0};
            long long size{-1};
            std::size_t dataStart{0};
        };

        // The text header both formats share: comment lines, then "id", "size", "res" and "data" lines, each
        // "KEY VALUE" alone on its line.
        Parsed parseHeader(const std::string &path, const std::string &data, const std::string &firstLine)
        {
            if (data.compare(0, firstLine.size(), firstLine) != 0)
                throw Error(path, "first line", "expected '" + firstLine + "'");
            Parsed p;
            std::size_t pos = 0;
            for (int lines = 0; lines < 1000; ++lines)
            {
                const std::size_t end = data.find('\n', pos);
                if (end == std::string::npos)
                    throw Error(path, "header", "expected a 'data' line (file truncated)");
                std::string line = data.substr(pos, end - pos);
                pos = end + 1;
                if (!line.empty() && line.back() == '\r')
                    line.pop_back();
                if (line.empty() || line[0] == '#')
                    continue;
                std::istringstream ls(line);
                std::string token;
                ls >> token;
                // One "KEY VALUE" a line: OctoMap reads the header as a stream of words, so anything more on the
                // line would be read as another key (a second "size" that OctoMap believes and this check missed).
                const auto value = [&](auto &v)
                {
                    ls >> v;
                    if (!ls || !(ls >> std::ws).eof())
                        throw Error(path, token, "expected '" + token + " VALUE' alone on its line", "'" + line + "'");
                };
                if (token == "id")
                    value(p.id);
                else if (token == "size")
                    value(p.size);
                else if (token == "res")
                    value(p.resolution);
                else if (token == "data")
                {
                    p.dataStart = pos;
                    if (!(p.resolution > 0.0) || !std::isfinite(p.resolution))
                        throw Error(path, "res", "expected a positive resolution in the header");
                    if (p.size < 0)
                        throw Error(path, "size", "expected a node count in the header");
                    return p;
                }
                else
                    throw Error(path, "header", "expected id, size, res or data, got '" + token + "'");
            }
            throw Error(path, "header", "expected a 'data' line");
        }

        // .bt data: per inner node two bytes, two bits per child (00 unknown, 01 occupied leaf, 10 free leaf,
        // 11 inner node, recursed into). Returns the bytes used; throws when the data ends early or is too deep.
        std::size_t walkBinary(const std::string &path, const std::string &data, std::size_t pos, unsigned depth,
                               std::size_t &nodes)
        {
            if (data.size() < pos + 2)
                throw Error(path, "data", "expected more node data (file truncated)");
            const auto a = static_cast<unsigned char>(data[pos]), b = static_cast<unsigned char>(data[pos + 1]);
            pos += 2;
            for (unsigned i = 0; i < 8; ++i)
            {
                const unsigned byte = i < 4 ? a : b;
                const unsigned j = i % 4;
                const bool b0 = (byte >> (2 * j)) & 1u, b1 = (byte >> (2 * j + 1)) & 1u;
                if (b0 || b1)
                    ++nodes;
                if (b0 && b1)
                {
                    if (depth + 1 >= 16)
                        throw Error(path, "data", "expected at most 16 tree levels (corrupt node data)");
                    pos = walkBinary(path, data, pos, depth + 1, nodes);
                }
            }
            return pos;
        }

        // .ot data: per node a float log-odds and a child bitmask byte, children follow depth-first.
        std::size_t walkFull(const std::string &path, const std::string &data, std::size_t pos, unsigned depth,
                             std::size_t &nodes)
        {
            if (data.size() < pos + 5)
                throw Error(path, "data", "expected more node data (file truncated)");
            float value;
            std::memcpy(&value, data.data() + pos, 4);
            if (!std::isfinite(value))
                throw Error(path, "data", "expected finite log-odds values (corrupt node data)");
            const auto children = static_cast<unsigned char>(data[pos + 4]);
            pos += 5;
            ++nodes;
            if (children != 0 && depth >= 16)
                throw Error(path, "data", "expected at most 16 tree levels (corrupt node data)");
            for (unsigned i = 0; i < 8; ++i)
                if ((children >> i) & 1u)
                    pos = walkFull(path, data, pos, depth + 1, nodes);
            return pos;
        }

    } // namespace

    std::shared_ptr<octomap::OcTree> loadMap(const std::string &path)
    {
        const std::string ext = extensionOf(path);
        if (ext != ".bt" && ext != ".ot")
            throw Error(path, "extension", "expected a .bt or .ot OctoMap file");
        const std::string data = readFile(path);
        if (ext == ".bt")
        {
            const Parsed h = parseHeader(path, data, "# Octomap OcTree binary file");
            if (!h.id.empty() && h.id != "OcTree")
                throw Error(path, "id", "expected OcTree, got '" + h.id + "'");
            std::size_t nodes = h.size > 0 ? 1 : 0;
            if (h.size > 0)
                walkBinary(path, data, h.dataStart, 0, nodes);
            if (static_cast<long long>(nodes) != h.size)
                throw Error(path, "size",
                            "expected " + std::to_string(h.size) + " nodes as the header says, the data has " +
                                std::to_string(nodes));
            auto tree = std::make_shared<octomap::OcTree>(h.resolution);
            std::istringstream in(data);
            if (!tree->readBinary(in))
                throw Error(path, "data", "OctoMap could not read the binary tree");
            return tree;
        }
        const Parsed h = parseHeader(path, data, "# Octomap OcTree file");
        if (h.id != "OcTree")
            throw Error(path, "id", "expected OcTree (other tree types are not supported), got '" + h.id + "'");
        std::size_t nodes = 0;
        if (h.size > 0)
            walkFull(path, data, h.dataStart, 0, nodes);
        if (static_cast<long long>(nodes) != h.size)
            throw Error(path, "size",
                        "expected " + std::to_string(h.size) + " nodes as the header says, the data has " +
                            std::to_string(nodes));
        std::istringstream in(data);
        std::unique_ptr<octomap::AbstractOcTree> abstract(octomap::AbstractOcTree::read(in));
        auto *tree = dynamic_cast<octomap::OcTree *>(abstract.get());
        if (tree == nullptr)
            throw Error(path, "data", "OctoMap could not read the tree");
        abstract.release();
        return std::shared_ptr<octomap::OcTree>(tree);
    }

    void saveMap(const octomap::OcTree &tree, const std::string &path)
    {
        const std::string ext = extensionOf(path);
        bool ok;
        if (ext == ".bt")
            ok = tree.writeBinaryConst(path);
        else if (ext == ".ot")
            ok = tree.write(path);
        else
            throw Error(path, "extension", "expected .bt or .ot");
        if (!ok)
            throw Error(path, "file", "cannot write the map");
    }

    MapInfo mapInfo(const octomap::OcTree &tree)
    {
        MapInfo info;
        info.resolution = tree.getResolution();
        info.nodes = tree.size();
        info.memoryBytes = tree.memoryUsage();
        info.occupancyThreshold = tree.getOccupancyThres();
        if (tree.getRoot() == nullptr)
            return info;
        for (auto it = tree.begin_leafs(), end = tree.end_leafs(); it != end; ++it)
        {
            ++info.leaves;
            const double s = it.getSize();
            if (tree.isNodeOccupied(*it))
            {
                ++info.occupiedLeaves;
                info.occupiedVolume += s * s * s;
            }
            else
            {
                ++info.freeLeaves;
                info.freeVolume += s * s * s;
            }
        }
        tree.getMetricMin(info.min[0], info.min[1], info.min[2]);
        tree.getMetricMax(info.max[0], info.max[1], info.max[2]);
        return info;
    }
} // namespace arcnav
