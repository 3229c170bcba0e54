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

#include "arcnav/sim/World.h"

#include <cmath>
#include <fstream>

#include <assimp/Importer.hpp>
#include <assimp/postprocess.h>
#include <assimp/scene.h>

namespace arcnav
{
    namespace sim
    {
        Mesh loadMesh(const std::string &path, const std::string &name, double scale, double yaw,
                      const Eigen::Vector3d &position, const std::string &file, const std::string &field)
        {
            if (!std::ifstream(path).good())
                throw Error(file, field, "expected a readable mesh file", "'" + path + "' (missing or unreadable)");
            Assimp::Importer importer;
            const aiScene *scene = importer.ReadFile(path, aiProcess_Triangulate | aiProcess_PreTransformVertices);
            if (scene == nullptr)
                throw Error(file, field, "expected a mesh assimp can read (.stl, .obj, .ply, .dae, ...)",
                                 "'" + path + "': " + importer.GetErrorString());
            const double c = std::cos(yaw), s = std::sin(yaw);
            auto place = [&](const aiVector3D &v) -> Eigen::Vector3d
            {
                const Eigen::Vector3d p = scale * Eigen::Vector3d(v.x, v.y, v.z);
                return Eigen::Vector3d(c * p.x() - s * p.y(), s * p.x() + c * p.y(), p.z()) + position;
            };
            Mesh mesh;
            mesh.name = name;
            for (unsigned int m = 0; m < scene->mNumMeshes; ++m)
            {
                const aiMesh *am = scene->mMeshes[m];
                for (unsigned int f = 0; f < am->mNumFaces; ++f)
                {
                    const aiFace &face = am->mFaces[f];
                    if (face.mNumIndices == 3)
                        mesh.triangles.push_back({place(am->mVertices[face.mIndices[0]]),
                                                  place(am->mVertices[face.mIndices[1]]),
                                                  place(am->mVertices[face.mIndices[2]])});
                }
            }
            if (mesh.triangles.empty())
                throw Error(file, field, "expected a mesh with at least one triangle", "'" + path + "'");
            mesh.updateBounds();
            return mesh;
        }
    } // namespace sim
} // namespace arcnav
