// Local numbering of a tetrahedron's nodes, edges and faces (VTK's tetra order),
// shared by the geometry and the mesh code.
#pragma once

namespace localremesh
{
/// Local numbering used throughout the core (VTK's tetra numbering).
/// Edge i joins kTetEdges[i]; edge 5-i is the edge opposite edge i.
constexpr int kTetEdges[6][2] = { { 0, 1 }, { 0, 2 }, { 0, 3 }, { 1, 2 }, { 1, 3 }, { 2, 3 } };
/// Face f is opposite vertex f; its vertices are ordered so that the face
/// normal points out of a positively oriented tet.
constexpr int kTetFaces[4][3] = { { 1, 2, 3 }, { 0, 3, 2 }, { 0, 1, 3 }, { 0, 2, 1 } };
/// kTetEdgeIndex[a][b]: the kTetEdges index of edge (a, b), -1 on the diagonal.
constexpr int kTetEdgeIndex[4][4] = { { -1, 0, 1, 2 }, { 0, -1, 3, 4 }, { 1, 3, -1, 5 },
  { 2, 4, 5, -1 } };
} // namespace localremesh
