// Small conforming meshes for the core tests.
#pragma once

#include "Predicates.h"
#include "TetMesh.h"

#include <algorithm>

namespace localremesh::fixtures
{
/// The unit cube cut into n^3 cells of 6 tets each (Kuhn's triangulation: every
/// tet follows a monotone path from a cell's low corner to its high corner),
/// positively oriented.
inline TetMesh KuhnCube(int n)
{
  std::vector<Vec3> points;
  auto id = [n](int i, int j, int k) { return Index(i + (n + 1) * (j + (n + 1) * k)); };
  for (int k = 0; k <= n; ++k)
    for (int j = 0; j <= n; ++j)
      for (int i = 0; i <= n; ++i)
        points.push_back({ double(i) / n, double(j) / n, double(k) / n });
  std::vector<Tet> tets;
  for (int k = 0; k < n; ++k)
    for (int j = 0; j < n; ++j)
      for (int i = 0; i < n; ++i)
      {
        int axes[3] = { 0, 1, 2 };
        do
        {
          int c[3] = { i, j, k };
          Tet t;
          t[0] = id(c[0], c[1], c[2]);
          for (int s = 0; s < 3; ++s)
          {
            ++c[axes[s]];
            t[s + 1] = id(c[0], c[1], c[2]);
          }
          if (Orient3D(points[t[0]], points[t[1]], points[t[2]], points[t[3]]) < 0)
          {
            std::swap(t[2], t[3]);
          }
          tets.push_back(t);
        } while (std::next_permutation(axes, axes + 3));
      }
  TetMesh mesh(points, tets);
  mesh.BuildAdjacency();
  return mesh;
}
} // namespace localremesh::fixtures
