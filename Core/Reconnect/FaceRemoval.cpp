#include "Reconnect/FaceRemoval.h"

#include "Base/TetTopology.h"
#include "Base/ThreadScratch.h"

#include <algorithm>

namespace localremesh
{
namespace
{
Index ApexOpposite(const TetMesh& mesh, Index t, const std::array<Index, 3>& face)
{
  for (Index v : mesh.Nodes(t))
  {
    if (v != face[0] && v != face[1] && v != face[2])
    {
      return v;
    }
  }
  return kNoIndex;
}

// A sandwiched face, its vertices ordered so that u is on its positive side,
// its two tets, and its place in the search tree.
struct Node
{
  std::array<Index, 3> V;
  Index TU, TW;
  int ParentEdge = -1;          ///< edge (V[i], V[i+1]) shared with the parent
  int Child[3] = { -1, -1, -1 }; ///< node across each edge, -1 when none
  double Value = 0.0;           ///< best worst quality of the subtree's new tets
  bool Take[3] = { false, false, false };
};

struct Scratch
{
  std::vector<Node> Nodes;
  std::vector<std::array<Index, 3>> Seen;
  std::vector<int> Chosen;
  std::vector<std::pair<Index, Index>> Directed;
  std::vector<Index> Vertices;
};

// The two nodes the faces are sandwiched between.
struct Apexes
{
  Index U, W;
};

// The tree of faces sandwiched between u and w, grown breadth first from
// `first` (at most search.MaxFaces), into scratch.Nodes.
void GrowSandwich(const TetMesh& mesh, const Node& first, Apexes apexes, const FaceRemovalSearch& search,
  Scratch& scratch)
{
  const Index u = apexes.U, w = apexes.W;
  const int maxFaces = search.MaxFaces;
  const std::function<bool(Index, int)>& removable = search.Removable;
  std::vector<Node>& nodes = scratch.Nodes;
  std::vector<std::array<Index, 3>>& seen = scratch.Seen;
  nodes.assign(1, first);
  seen.clear();
  // few faces: a linear search beats a set
  auto key = [](std::array<Index, 3> v) {
    std::sort(v.begin(), v.end());
    return v;
  };
  auto firstVisit = [&seen](const std::array<Index, 3>& k) {
    if (std::find(seen.begin(), seen.end(), k) != seen.end())
    {
      return false;
    }
    seen.push_back(k);
    return true;
  };
  firstVisit(key(first.V));

  for (std::size_t n = 0; n < nodes.size() && static_cast<int>(nodes.size()) < maxFaces; ++n)
  {
    for (int i = 0; i < 3 && static_cast<int>(nodes.size()) < maxFaces; ++i)
    {
      if (i == nodes[n].ParentEdge)
      {
        continue;
      }
      const Index x = nodes[n].V[i], y = nodes[n].V[(i + 1) % 3], z = nodes[n].V[(i + 2) % 3];
      const Index tu = nodes[n].TU, twn = nodes[n].TW;
      const int zu = LocalIndex(mesh.Nodes(tu), z), zw = LocalIndex(mesh.Nodes(twn), z);
      const Index tu2 = mesh.Neighbour(tu, zu);
      const Index tw2 = mesh.Neighbour(twn, zw);
      if (tu2 == kNoIndex || tw2 == kNoIndex || !removable(tu, zu) || !removable(twn, zw))
      {
        continue;
      }
      const Index v = ApexOpposite(mesh, tu2, { u, x, y });
      Node next;
      next.V = { y, x, v }; // across the shared edge the order flips
      next.TU = tu2;
      next.TW = tw2;
      const int uIn2 = LocalIndex(mesh.Nodes(tu2), u);
      if (mesh.Neighbour(tu2, uIn2) != tw2 || ApexOpposite(mesh, tw2, next.V) != w ||
        !removable(tu2, uIn2) || !firstVisit(key(next.V)))
      {
        continue; // not sandwiched between u and w, or already in the tree
      }
      next.ParentEdge = 0; // (y, x) is edge 0 of the child
      nodes[n].Child[i] = static_cast<int>(nodes.size());
      nodes.push_back(next);
    }
  }
}

// Bottom-up dynamic programme: each edge of a taken face either stays a
// boundary edge (a new tet (w, u, x, y)) or hands over to the child face;
// each node's Value is the best worst quality of its subtree's new tets.
void RateSandwich(const TetMesh& mesh, Index u, Index w, Objective objective, std::vector<Node>& nodes)
{
  auto edgeTet = [&](const Node& node, int i) {
    return Tet{ w, u, node.V[i], node.V[(i + 1) % 3] };
  };
  auto tetQuality = [&](const Tet& tet) {
    return TetObjective(objective, mesh.Point(tet[0]), mesh.Point(tet[1]), mesh.Point(tet[2]),
      mesh.Point(tet[3]));
  };
  for (int n = static_cast<int>(nodes.size()) - 1; n >= 0; --n)
  {
    Node& node = nodes[n];
    node.Value = kAboveEveryObjective;
    for (int i = 0; i < 3; ++i)
    {
      if (i == node.ParentEdge)
      {
        continue;
      }
      double value = tetQuality(edgeTet(node, i));
      if (node.Child[i] >= 0 && nodes[node.Child[i]].Value > value)
      {
        value = nodes[node.Child[i]].Value;
        node.Take[i] = true;
      }
      node.Value = std::min(node.Value, value);
    }
  }
}

// The new tets (w, u, x, y) over the rim of the faces the programme took;
// none unless those faces form a disk with every vertex on its rim (or the
// new tets would not fill the cavity).
std::vector<Tet> ChosenDisk(const std::vector<Node>& nodes, Index u, Index w, Scratch& scratch)
{
  std::vector<int>& chosen = scratch.Chosen;
  std::vector<std::pair<Index, Index>>& directed = scratch.Directed;
  std::vector<Index>& vertices = scratch.Vertices;
  chosen.assign(1, 0);
  for (std::size_t c = 0; c < chosen.size(); ++c)
  {
    for (int i = 0; i < 3; ++i)
    {
      if (nodes[chosen[c]].Take[i])
      {
        chosen.push_back(nodes[chosen[c]].Child[i]);
      }
    }
  }
  directed.clear();
  vertices.clear();
  for (int n : chosen)
  {
    for (int i = 0; i < 3; ++i)
    {
      directed.push_back({ nodes[n].V[i], nodes[n].V[(i + 1) % 3] });
      vertices.push_back(nodes[n].V[i]);
    }
  }
  std::sort(directed.begin(), directed.end());
  std::sort(vertices.begin(), vertices.end());
  vertices.erase(std::unique(vertices.begin(), vertices.end()), vertices.end());
  std::vector<Tet> newTets;
  for (const auto& [x, y] : directed)
  {
    if (!std::binary_search(directed.begin(), directed.end(), std::make_pair(y, x)))
    {
      newTets.push_back({ w, u, x, y });
    }
  }
  if (newTets.size() != chosen.size() + 2 || vertices.size() != newTets.size())
  {
    newTets.clear();
  }
  return newTets;
}
} // namespace

FaceRemoval BestMultiFaceRemoval(const TetMesh& mesh, Index t, int f, const FaceRemovalSearch& search)
{
  FaceRemoval result;
  const Index tw = mesh.Neighbour(t, f);
  if (tw == kNoIndex || !search.Removable(t, f))
  {
    return result;
  }
  const Tet& root = mesh.Nodes(t);
  const Index u = root[f];
  // kTetFaces is ordered outward, so u lies on its negative side: reverse it.
  Node first;
  first.V = { root[kTetFaces[f][0]], root[kTetFaces[f][2]], root[kTetFaces[f][1]] };
  first.TU = t;
  first.TW = tw;
  const Index w = ApexOpposite(mesh, tw, first.V);
  // Scratch space kept per thread: this runs for every face of every bad tet.
  static const ScratchSlot<Scratch> slot;
  Scratch& scratch = slot.Get();
  GrowSandwich(mesh, first, { u, w }, search, scratch);
  RateSandwich(mesh, u, w, search.Quality, scratch.Nodes);
  std::vector<Tet> newTets = ChosenDisk(scratch.Nodes, u, w, scratch);
  if (newTets.empty())
  {
    return result;
  }
  // the root's value: the smallest quality over exactly these tets (each
  // boundary edge of the chosen faces is an edge tet the programme rated)
  result.Quality = scratch.Nodes[0].Value;
  result.U = u;
  result.W = w;
  result.NewTets = std::move(newTets);
  result.Faces = static_cast<int>(scratch.Chosen.size());
  for (int n : scratch.Chosen)
  {
    result.Cavity.push_back(scratch.Nodes[n].TU);
    result.Cavity.push_back(scratch.Nodes[n].TW);
  }
  return result;
}
} // namespace localremesh
