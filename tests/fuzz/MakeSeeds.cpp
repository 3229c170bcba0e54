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

// fuzz_make_seeds OUT SOURCE: writes the seed corpus of every fuzz target into OUT/<target>/, each file prefixed with
// the byte by which its target picks the format. Binary formats come from the project's writers and OctoMap's; text
// formats are small examples of every construct, plus the project's own problem sets, configurations and meshes
// from SOURCE.

#include <bzlib.h>
#include <zlib.h>

#include <cstdint>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <iterator>
#include <string>
#include <vector>

#include <octomap/OcTree.h>
#include <octomap/ScanGraph.h>

#include "arcnav/common/Image.h"
#include "arcnav/mapping/MapIO.h"
#include "arcnav/mapping/PointCloudIO.h"

namespace fs = std::filesystem;

namespace
{
    fs::path out;

    std::string slurp(const fs::path &p)
    {
        std::ifstream in(p, std::ios::binary);
        return std::string((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    }

    void seed(const std::string &target, const std::string &name, unsigned char selector, const std::string &bytes,
              bool withSelector = true)
    {
        fs::create_directories(out / target);
        std::ofstream f(out / target / name, std::ios::binary);
        if (withSelector)
            f.put(char(selector));
        f << bytes;
    }

    void textSeed(const std::string &target, const std::string &name, const std::string &text)
    {
        seed(target, name, 0, text, false);
    }

    /** Writes with \e write to a scratch file named \e name and returns its bytes. */
    template <class Write>
    std::string written(const std::string &name, Write &&write)
    {
        const fs::path p = out / ".scratch" / name;
        fs::create_directories(p.parent_path());
        write(p.string());
        return slurp(p);
    }

    std::string gzip(const std::string &data)
    {
        return written("data.gz",
                       [&](const std::string &p)
                       {
                           gzFile f = gzopen(p.c_str(), "wb");
                           gzwrite(f, data.data(), unsigned(data.size()));
                           gzclose(f);
                       });
    }

    std::string bzip2(const std::string &data)
    {
        std::vector<char> buffer(data.size() + data.size() / 100 + 600);
        unsigned int length = unsigned(buffer.size());
        std::vector<char> in(data.begin(), data.end());
        BZ2_bzBuffToBuffCompress(buffer.data(), &length, in.data(), unsigned(in.size()), 9, 0, 30);
        return std::string(buffer.data(), length);
    }

    template <class T>
    std::string raw(const T &v)
    {
        return std::string(reinterpret_cast<const char *>(&v), sizeof(T));
    }

    void maps()
    {
        octomap::OcTree tree(0.1);
        for (int i = 0; i < 4; ++i)
            tree.updateNode(octomap::point3d(0.1f * float(i), 0.05f, 0.3f), true);
        tree.updateNode(octomap::point3d(-0.2f, -0.2f, 0.0f), false);
        seed("octomap", "small.bt", 0, written("m.bt", [&](const std::string &p) { arcnav::saveMap(tree, p); }));
        seed("octomap", "small.ot", 1, written("m.ot", [&](const std::string &p) { arcnav::saveMap(tree, p); }));
    }

    void clouds()
    {
        const arcnav::PointCloud points{{0.0, 0.0, 0.0}, {1.0, 2.0, 3.0}, {-0.5, 0.25, 1.5}};
        const std::string ply = written("c.ply", [&](const std::string &p) { arcnav::savePointCloud(p, points); });
        const std::string pcd = written("c.pcd", [&](const std::string &p) { arcnav::savePointCloud(p, points); });
        const std::string xyz = "# x y z\n0 0 0\n1 2 3\n-0.5 0.25 1.5\n";
        seed("point_cloud", "binary.ply", 0, ply);
        seed("point_cloud", "ascii.ply", 0,
             "ply\nformat ascii 1.0\ncomment seed\nelement vertex 2\nproperty float x\nproperty float y\n"
             "property float z\nproperty uchar red\nelement face 0\nproperty list uchar int vertex_indices\n"
             "end_header\n0 0 0 255\n1 2 3 0\n");
        seed("point_cloud", "ascii.pcd", 1, pcd);
        std::string binaryPcd = "# .PCD v0.7\nVERSION 0.7\nFIELDS x y z\nSIZE 4 4 4\nTYPE F F F\nCOUNT 1 1 1\n"
                                "WIDTH 2\nHEIGHT 1\nVIEWPOINT 0 0 0 1 0 0 0\nPOINTS 2\nDATA binary\n";
        for (const float v : {0.0f, 1.0f, 2.0f, 3.0f, 4.0f, 5.0f})
            binaryPcd += raw(v);
        seed("point_cloud", "binary.pcd", 1, binaryPcd);
        seed("point_cloud", "points.xyz", 2, xyz);
        seed("point_cloud", "points.xyz.gz", 3, gzip(xyz));
        seed("point_cloud", "points.xyz.bz2", 4, bzip2(xyz));
        seed("point_cloud", "binary.ply.gz", 5, gzip(ply));
        seed("point_cloud", "ascii.pcd.bz2", 6, bzip2(pcd));
    }

    void depthImages()
    {
        arcnav::Gray16Image image;
        image.width = 4;
        image.height = 3;
        image.pixels = {0, 1000, 2000, 65535, 500, 500, 500, 500, 0, 0, 1, 2};
        seed("depth_image", "depth.png", 0,
             written("d.png", [&](const std::string &p) { arcnav::writePng(p, image); }));
        std::string pfm = "Pf\n4 3\n-1.0\n";
        for (int i = 0; i < 12; ++i)
            pfm += raw(float(0.5 * i));
        seed("depth_image", "depth.pfm", 1, pfm);
    }

    void scanGraphs()
    {
        octomap::ScanGraph graph;
        for (int n = 0; n < 2; ++n)
        {
            auto *scan = new octomap::Pointcloud();
            scan->push_back(1.0f, 0.0f, 0.5f);
            scan->push_back(1.0f, 0.5f, 0.5f);
            graph.addNode(scan, octomap::pose6d(0.5f * float(n), 0, 0, 0, 0, 0.1f * float(n)));
        }
        graph.addEdge(0, 1);
        seed("scan_graph", "two.graph", 0, written("g.graph", [&](const std::string &p) { graph.writeBinary(p); }),
             false);
    }

    void meshes(const fs::path &source)
    {
        const std::string asciiStl = "solid t\nfacet normal 0 0 1\nouter loop\nvertex 0 0 0\nvertex 1 0 0\n"
                                     "vertex 0 1 0\nendloop\nendfacet\nendsolid t\n";
        std::string binaryStl(80, ' ');
        binaryStl += raw(std::uint32_t(1));
        for (const float v : {0.f, 0.f, 1.f, 0.f, 0.f, 0.f, 1.f, 0.f, 0.f, 0.f, 1.f, 0.f})
            binaryStl += raw(v);
        binaryStl += raw(std::uint16_t(0));
        seed("mesh", "ascii.stl", 0, asciiStl);
        seed("mesh", "binary.stl", 0, binaryStl);
        seed("mesh", "joined.stl", 4, asciiStl);
        seed("mesh", "omplapp.stl", 8, binaryStl);
        seed("mesh", "tetra.obj", 1,
             "o t\nv 0 0 0\nv 1 0 0\nv 0 1 0\nv 0 0 1\nvn 0 0 1\nf 1 2 3\nf 1//1 2//1 4//1\n"
             "f 1 3 4 2\n");
        seed("mesh", "tri.ply", 2,
             "ply\nformat ascii 1.0\nelement vertex 3\nproperty float x\nproperty float y\nproperty float z\n"
             "element face 1\nproperty list uchar int vertex_indices\nend_header\n0 0 0\n1 0 0\n0 1 0\n3 0 1 2\n");
        seed("mesh", "tri.dae", 3,
             "<?xml version=\"1.0\"?>\n<COLLADA xmlns=\"http://www.collada.org/2005/11/COLLADASchema\" "
             "version=\"1.4.1\">\n<library_geometries><geometry id=\"g\"><mesh>\n"
             "<source id=\"p\"><float_array id=\"a\" count=\"9\">0 0 0 1 0 0 0 1 0</float_array>\n"
             "<technique_common><accessor source=\"#a\" count=\"3\" stride=\"3\"><param name=\"X\" "
             "type=\"float\"/><param name=\"Y\" type=\"float\"/><param name=\"Z\" type=\"float\"/>"
             "</accessor></technique_common></source>\n<vertices id=\"v\"><input semantic=\"POSITION\" "
             "source=\"#p\"/></vertices>\n<triangles count=\"1\"><input semantic=\"VERTEX\" source=\"#v\" "
             "offset=\"0\"/><p>0 1 2</p></triangles>\n</mesh></geometry></library_geometries>\n"
             "<library_visual_scenes><visual_scene id=\"s\"><node><instance_geometry url=\"#g\"/></node>"
             "</visual_scene></library_visual_scenes>\n<scene><instance_visual_scene url=\"#s\"/></scene>\n"
             "</COLLADA>\n");
        for (const char *file : {"robot_box.stl", "robot_l.stl", "wall_window.obj"})
        {
            const fs::path p = source / "benchmarks/problems/meshes" / file;
            if (fs::exists(p))
                seed("mesh", std::string("project_") + file, p.extension() == ".obj" ? 1 : 0, slurp(p));
        }
    }

    void worlds()
    {
        textSeed("sim_world", "objects.yaml",
                 "name: seed\nfloor: true\nobjects:\n"
                 "  - {type: room, name: walls, min: [0, 0], max: [6, 5], height: 2.5, thickness: 0.1}\n"
                 "  - {type: table, name: t, center: [2, 2], size: [1.2, 0.8], height: 0.75}\n"
                 "  - {type: chair, name: c, center: [2, 1.3], yaw: 1.57}\n"
                 "  - {type: box, name: b, center: [4, 4, 0.5], size: [0.5, 0.5, 1.0], yaw: 0.3}\n"
                 "  - {type: cylinder, name: p, center: [5, 1], radius: 0.15, height: 2.5}\n"
                 "  - {type: mesh, name: m, file: box.stl, position: [3, 3, 0], scale: 0.5, yaw: 0.2}\n"
                 "  - {type: mesh, name: o, file: box.obj}\n"
                 "people:\n"
                 "  - {name: p1, start: [1, 4], end: [5, 4], speed: 0.8, start_time: 2.0, ping_pong: true}\n");
        textSeed("sim_world", "block.yaml",
                 "name: block\nfloor: false\nobjects:\n  - type: box\n    name: b\n"
                 "    center: [1, 1, 1]\n    size: [1, 1, 1]\npeople: []\n");
    }

    void configs(const fs::path &source)
    {
        const std::string planar = "frequency: 50\ntwo_d_mode: true\nsmooth_lagged_data: true\nhistory_length: 2.0\n"
                                   "odom0: odom.csv\nodom0_config: [false, false, false, false, false, false,\n"
                                   "  true, true, false, false, false, true, false, false, false]\n"
                                   "odom0_twist_rejection_threshold: 5.0\nimu0: imu.csv\n"
                                   "imu0_config: [false, false, false, false, false, false,\n"
                                   "  false, false, false, false, false, true, true, true, false]\n"
                                   "imu0_remove_gravitational_acceleration: true\n"
                                   "initial_state: [2.0, 1.2, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0]\n"
                                   "process_noise_covariance: [0.05, 0.05, 0.06, 0.03, 0.03, 0.06, 0.025, 0.025, "
                                   "0.04, 0.01, 0.01, 0.02, 0.01, 0.01, 0.015]\n";
        textSeed("ekf_config", "planar.yaml", planar);
        seed(
            "sensor_csv", "odom.csv", 0,
            "t,vx,vy,vz,wx,wy,wz,var_vx,var_vy,var_vz,var_wx,var_wy,var_wz\n"
            "0.00,0.5,0,0,0,0,0.1,1e-4,1e-4,1e-4,1e-4,1e-4,1e-4\n0.02,0.5,0,0,0,0,0.1,1e-4,1e-4,1e-4,1e-4,1e-4,1e-4\n");
        seed("sensor_csv", "imu.csv", 1,
             "t,qx,qy,qz,qw,wx,wy,wz,ax,ay,az,var_roll,var_pitch,var_yaw,var_wx,var_wy,var_wz,var_ax,var_ay,var_az\n"
             "0.000,0,0,0,1,0,0,0.1,0.2,0,9.81,1e-3,1e-3,1e-3,1e-4,1e-4,1e-4,1e-2,1e-2,1e-2\n"
             "0.005,0,0,0,1,0,0,0.1,0.2,0,9.81,-1,1e-3,1e-3,1e-4,1e-4,1e-4,1e-2,1e-2,1e-2\n");
        seed("sensor_csv", "poses.tum", 2, "# t x y z qx qy qz qw\n0.0 1 2 0 0 0 0 1\n0.1 1.05 2 0 0 0 0.05 0.99875\n");
        textSeed("controller_config", "nav2.yaml",
                 "FollowPath:\n  plugin: nav2_regulated_pure_pursuit_controller::RegulatedPurePursuitController\n"
                 "  desired_linear_vel: 0.8\n  lookahead_time: 1.5\n  use_rotate_to_heading: false\n");
        textSeed("controller_config", "flat.yaml", "desired_linear_vel: 0.5\nmin_lookahead_dist: 0.3\n");
        int n = 0;
        for (const char *dir : {"benchmarks/problems/sets", "benchmarks/problems/sets/cfg",
                                "benchmarks/problems/sets/rigid", "tests/benchmarks/configs"})
        {
            if (!fs::is_directory(source / dir))
                continue;
            for (const auto &e : fs::directory_iterator(source / dir))
            {
                const std::string ext = e.path().extension().string();
                if (ext == ".yaml" || ext == ".cfg")
                    seed("problem_set", std::to_string(n++) + "_" + e.path().filename().string(), ext == ".cfg",
                         slurp(e.path()));
            }
        }
    }

    void cliValues()
    {
        const std::vector<std::pair<unsigned char, std::string>> values = {{0, "1.5,2,0.25"},
                                                                           {0, "1e3 -2.5e-1 0x10"},
                                                                           {1, "point"},
                                                                           {1, "sphere:0.3"},
                                                                           {1, "spheres:0,0,0.42,0.36;0,0,0.81,0.36"},
                                                                           {1, "box:0.5,0.4,1.0"},
                                                                           {2, "BITstar2"},
                                                                           {2, "2BIT*"},
                                                                           {2, "rrtconnect"},
                                                                           {3, "se2"},
                                                                           {3, "r3"},
                                                                           {4, "fast"},
                                                                           {4, "fcl"},
                                                                           {5, "occupied"},
                                                                           {6, "hidden"},
                                                                           {7, "0:10"}};
        int n = 0;
        for (const auto &[selector, text] : values)
            seed("cli_values", std::to_string(n++), selector, text);
    }
} // namespace

int main(int argc, char **argv)
{
    if (argc != 3)
    {
        std::cerr << "usage: fuzz_make_seeds OUT_DIR SOURCE_DIR\n";
        return 2;
    }
    out = argv[1];
    const fs::path source = argv[2];
    try
    {
        fs::remove_all(out); // the seeds of an earlier version go

        maps();
        clouds();
        depthImages();
        scanGraphs();
        meshes(source);
        worlds();
        configs(source);
        cliValues();
        fs::remove_all(out / ".scratch");
    }
    catch (const std::exception &e)
    {
        std::cerr << "fuzz_make_seeds: " << e.what() << "\n";
        return 1;
    }
    std::cout << "seeds written to " << out << "\n";
    return 0;
}
