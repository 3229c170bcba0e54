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
                throw WorldError(file, field, "a readable mesh file", "'" + path + "' (missing or unreadable)");
            Assimp::Importer importer;
            const aiScene *scene = importer.ReadFile(path, aiProcess_Triangulate | aiProcess_PreTransformVertices);
            if (scene == nullptr)
                throw WorldError(file, field, "a mesh assimp can read (.stl, .obj, .ply, .dae, ...)",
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
                throw WorldError(file, field, "a mesh with at least one triangle", "'" + path + "'");
            mesh.updateBounds();
            return mesh;
        }
    } // namespace sim
} // namespace arcnav
