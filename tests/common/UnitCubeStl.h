// A unit cube as an ASCII STL, for tests of mesh objects in simulator worlds.
#ifndef ARCNAV_TESTS_UNIT_CUBE_STL_H
#define ARCNAV_TESTS_UNIT_CUBE_STL_H

#include <array>
#include <fstream>
#include <string>

namespace arcnavtest
{
    /** Writes the cube [0, 1]^3 (12 triangles, outward winding) as ASCII STL to \a path. */
    inline void writeUnitCubeStl(const std::string &path)
    {
        const int quads[6][4][3] = {
            {{0, 0, 0}, {0, 1, 0}, {1, 1, 0}, {1, 0, 0}}, {{0, 0, 1}, {1, 0, 1}, {1, 1, 1}, {0, 1, 1}},
            {{0, 0, 0}, {1, 0, 0}, {1, 0, 1}, {0, 0, 1}}, {{0, 1, 0}, {0, 1, 1}, {1, 1, 1}, {1, 1, 0}},
            {{0, 0, 0}, {0, 0, 1}, {0, 1, 1}, {0, 1, 0}}, {{1, 0, 0}, {1, 1, 0}, {1, 1, 1}, {1, 0, 1}}};
        std::ofstream stl(path);
        stl << "solid cube\n";
        for (const auto &q : quads)
            for (const auto &tri : {std::array<int, 3>{0, 1, 2}, std::array<int, 3>{0, 2, 3}})
            {
                stl << "  facet normal 0 0 0\n    outer loop\n";
                for (int i : tri)
                    stl << "      vertex " << q[i][0] << " " << q[i][1] << " " << q[i][2] << "\n";
                stl << "    endloop\n  endfacet\n";
            }
        stl << "endsolid cube\n";
    }
} // namespace arcnavtest

#endif
