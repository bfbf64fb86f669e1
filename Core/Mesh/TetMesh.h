// The tetrahedral mesh every stage works on: flat arrays plus the adjacency
// the local operations need (tet-to-tet across faces, one tet per vertex for
// stars, edge rings), built in O(n). Tets live in slots; removed slots go to a
// free list and are reused, so local edits never renumber the mesh.
#pragma once

#include "Base/ParallelFor.h"
#include "Base/TetTopology.h"
#include "Base/Vec3.h"

#include <algorithm>
#include <array>
#include <cstdint>
#include <functional>
#include <string>
#include <vector>

namespace localremesh
{
/// 32-bit ids: half the memory and cache traffic of vtkIdType; 2^31 tets would need
/// far more memory than any machine this runs on.
using Index = std::int32_t;
constexpr Index kNoIndex = -1;
using Tet = std::array<Index, 4>;

/// Where node v is in tet t (0-3), or -1 when it is not.
inline int LocalIndex(const Tet& t, Index v)
{
  for (int i = 0; i < 4; ++i)
  {
    if (t[i] == v)
    {
      return i;
    }
  }
  return -1;
}

class TetMesh
{
public:
  TetMesh() = default;
  /// Takes the nodes and tets; call BuildAdjacency() before any query.
  TetMesh(std::vector<Vec3> points, std::vector<Tet> tets);

  /// Builds tet-to-tet adjacency in O(n) (faces bucketed by their smallest
  /// vertex). Returns an empty string, or what is wrong with the input
  /// (a face shared by three or more tets, an index out of range, a tet with
  /// a repeated vertex, duplicate tets). `tetName` names a tet slot in that
  /// message (default "tet <slot>"), so callers can speak of their own cells.
  /// The faces are matched through `parallelFor` when given (the same result).
  std::string BuildAdjacency(
    const std::function<std::string(Index)>& tetName = {}, const ParallelForFunction& parallelFor = {});

  Index NumberOfPoints() const { return static_cast<Index>(this->Points.size()); }
  /// Slots, including free ones; iterate these and test IsAlive().
  Index NumberOfSlots() const { return static_cast<Index>(this->Tets.size()); }
  Index NumberOfTets() const { return this->NumberOfSlots() - static_cast<Index>(this->FreeSlots.size()); }
  bool IsAlive(Index t) const { return this->Alive[t] != 0; }

  const Vec3& Point(Index v) const { return this->Points[v]; }
  const std::vector<Vec3>& GetPoints() const { return this->Points; }
  const Tet& Nodes(Index t) const { return this->Tets[t]; }
  void GetTetPoints(Index t, Vec3 (&p)[4]) const;

  /// The tet across face f (the face opposite local vertex f), or kNoIndex.
  Index Neighbour(Index t, int f) const { return this->Neighbours[4 * t + f]; }
  /// Some live tet that has v as a node, or kNoIndex for an unused node.
  Index IncidentTet(Index v) const { return this->VertexTet[v]; }
  /// All live tets that have v as a node (walk across faces around v). O(slots)
  /// for its scratch space: hot loops use the overload below.
  std::vector<Index> VertexStar(Index v) const;
  /// The same into `star`, in time linear in its size: `mark` (one entry per
  /// slot, all 0) is the caller's scratch space and is all 0 again on return.
  void VertexStar(Index v, std::vector<Index>& star, std::vector<char>& mark) const;

  /// The tets around edge (a, b), in order around the edge, and the link: the
  /// ring of nodes opposite the edge (Link[i] and Link[i+1] are the other two
  /// nodes of Ring[i]). Closed rings have Link.size() == Ring.size(); a ring
  /// that reaches the mesh boundary is open and has one node more.
  struct EdgeRing
  {
    std::vector<Index> Ring;
    std::vector<Index> Link;
    bool Closed = false;
  };
  /// `seed` is any live tet with both a and b; returns false when it has not,
  /// or when the tets around the edge do not form a proper ring or fan.
  bool GetEdgeRing(Index a, Index b, Index seed, EdgeRing& ring) const;

  /// The local edit every later stage is made of: removes the cavity tets,
  /// adds the new ones and glues them to each other and to the cavity's outer
  /// neighbours. Returns the slots of the new tets; none, with the mesh as it
  /// was and the reason in `why` (when given), when the new tets do not fill
  /// the cavity conformingly (topology only: orientation is the caller's to
  /// check). Routine on tangled input: callers try something else.
  /// `untangled`: the caller knows that no tet of the mesh is inverted or flat
  /// and the new tets are positive; the checks only a tangled mesh can fail
  /// (a new face or tet that exists outside the cavity) are skipped.
  /// `reshapeBoundary`: the new tets may leave faces of the cavity on the mesh
  /// boundary uncovered, and their faces of one new tet only become boundary
  /// faces (a retriangulated planar patch: that it covers the same surface is
  /// the caller's to check).
  std::vector<Index> ReplaceTets(const std::vector<Index>& cavity, const std::vector<Tet>& added,
    bool untangled = false, std::string* why = nullptr, bool reshapeBoundary = false);
  Index AddPoint(const Vec3& p);
  /// Moves node v (the tets around it change shape: callers check them first).
  void SetPoint(Index v, const Vec3& p) { this->Points[v] = p; }

  /// The tets of `slots` (sorted, live) as a mesh of their own, with its
  /// adjacency taken from this one's (a face to a tet outside is a boundary
  /// face there): tet i is slots[i]; `nodes` gets the node of this mesh of
  /// each node of the part.
  TetMesh SubMesh(const std::vector<Index>& slots, std::vector<Index>& nodes) const;

  /// Frees all but the tets (only NumberOfSlots/NumberOfTets/IsAlive/Nodes work
  /// afterwards): for callers done with the mesh but for writing out its cells.
  void KeepTetsOnly();

  /// Consistency check of the adjacency (for tests and debug builds): empty or
  /// the first problem found.
  std::string CheckAdjacency() const;
  /// Consistency of the tets' orientation: two positive tets (exact
  /// predicate) that share a face list it in opposite turns, else they lie on
  /// the same side of it and overlap (inverted tets, which tangled input has,
  /// are not compared). Empty or the first problem found.
  std::string CheckOrientation() const;

private:
  Index AddTet(const Tet& nodes);
  /// BuildAdjacency's steps: each node's tet (and the free slots), every
  /// face's neighbour, and the check for tets repeated; the first problem.
  std::string IndexNodes(const std::function<std::string(Index)>& name);
  std::string MatchFaces(const std::function<std::string(Index)>& name, const ParallelForFunction& parallelFor);
  std::string DuplicateTetsProblem(const std::function<std::string(Index)>& name) const;
  /// GetEdgeRing's step: across the face of t opposite `back` to the next tet
  /// (kNoIndex at the boundary) and the node it adds to the link.
  void WalkAcross(Index t, Index back, Index& next, Index& newNode) const;
  /// ReplaceTets' adjacency of the new tets (`slots`): `faces` theirs, (face,
  /// 4 i + f) for new tet i, and `outer` the cavity's with the tet behind, both sorted.
  void Glue(const std::vector<std::pair<std::array<Index, 3>, Index>>& faces,
    const std::vector<std::pair<std::array<Index, 3>, Index>>& outer, const std::vector<Index>& slots);
  void RemoveTet(Index t);

  std::vector<Vec3> Points;
  std::vector<Tet> Tets;
  std::vector<char> Alive;
  std::vector<Index> Neighbours; ///< 4 per slot
  std::vector<Index> VertexTet;
  std::vector<Index> FreeSlots;
};

/// Tet slot t has a node v with nodes[v] set (nodes beyond the vector's end count as unset).
inline bool HasNodeIn(const TetMesh& mesh, Index t, const std::vector<char>& nodes)
{
  const Tet& n = mesh.Nodes(t);
  return std::any_of(n.begin(), n.end(), [&](Index v) { return v < Index(nodes.size()) && nodes[v]; });
}

using FaceKeyType = std::array<Index, 3>;
using EdgeKeyType = std::array<Index, 2>;
/// The sorted node triple (a, b, c): a key for matching faces. (Inline, like
/// EdgeKey: every face and lock lookup makes one.)
inline FaceKeyType FaceKey(Index a, Index b, Index c)
{
  // a three-element sorting network
  if (a > b)
    std::swap(a, b);
  if (b > c)
    std::swap(b, c);
  if (a > b)
    std::swap(a, b);
  return { a, b, c };
}
/// The key of face f (the nodes but f) of tet nodes t.
inline FaceKeyType FaceKey(const Tet& t, int f)
{
  return FaceKey(t[f == 0 ? 1 : 0], t[f <= 1 ? 2 : 1], t[f <= 2 ? 3 : 2]);
}
/// Sorted node pair of edge e (kTetEdges) of tet nodes t.
inline EdgeKeyType EdgeKey(const Tet& t, int e)
{
  const Index a = t[kTetEdges[e][0]], b = t[kTetEdges[e][1]];
  return { std::min(a, b), std::max(a, b) };
}

/// Sorts keys and drops repeats (for binary_search over lists of keys).
template <typename Key>
void SortUnique(std::vector<Key>& keys)
{
  std::sort(keys.begin(), keys.end());
  keys.erase(std::unique(keys.begin(), keys.end()), keys.end());
}
struct FaceKeyHash
{
  std::size_t operator()(const FaceKeyType& k) const
  {
    std::size_t h = static_cast<std::size_t>(k[0]) * 0x9E3779B97F4A7C15ULL;
    h ^= static_cast<std::size_t>(k[1]) + 0x7F4A7C159E3779B9ULL + (h << 6) + (h >> 2);
    h ^= static_cast<std::size_t>(k[2]) + 0x94D049BB133111EBULL + (h << 6) + (h >> 2);
    return h;
  }
};
/// Debug builds (NDEBUG not defined: the sanitizer build among them) check,
/// after every pass of a stage, that the mesh is still one, as CGAL's
/// remeshing does under its debug macro: an adjacency that matches the tets,
/// and no two positive neighbours that overlap.
/// Release builds do nothing.
void CheckMeshInDebug(const TetMesh& mesh, const char* after);
} // namespace localremesh
