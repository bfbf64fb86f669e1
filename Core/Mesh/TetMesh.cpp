#include "Mesh/TetMesh.h"

#include "Base/TetTopology.h"
#include "Base/ThreadScratch.h"
#include "Mesh/Conformity.h"
#include "Mesh/FaceBuckets.h"
#include "Quality/Predicates.h"

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <tuple>
#include <unordered_map>

namespace localremesh
{
TetMesh::TetMesh(std::vector<Vec3> points, std::vector<Tet> tets)
  : Points(std::move(points))
  , Tets(std::move(tets))
{
  this->Alive.assign(this->Tets.size(), 1);
}

TetMesh TetMesh::SubMesh(const std::vector<Index>& slots, std::vector<Index>& nodes) const
{
  static const ScratchSlot<std::vector<Index>> localSlot;
  auto& local = localSlot.Get(); // all kNoIndex between uses
  local.resize(this->Points.size(), kNoIndex);
  nodes.clear();
  TetMesh part;
  part.Tets.reserve(slots.size());
  for (Index t : slots)
  {
    Tet n = this->Tets[t];
    for (Index& v : n)
    {
      if (local[v] == kNoIndex)
      {
        local[v] = static_cast<Index>(nodes.size());
        nodes.push_back(v);
      }
      v = local[v];
    }
    part.Tets.push_back(n);
  }
  part.Alive.assign(slots.size(), 1);
  part.Neighbours.assign(4 * slots.size(), kNoIndex);
  part.VertexTet.assign(nodes.size(), kNoIndex);
  for (std::size_t i = 0; i < slots.size(); ++i)
  {
    for (int f = 0; f < 4; ++f)
    {
      const Index n = this->Neighbours[4 * slots[i] + f];
      const auto at = std::lower_bound(slots.begin(), slots.end(), n);
      if (n != kNoIndex && at != slots.end() && *at == n)
      {
        part.Neighbours[4 * i + f] = static_cast<Index>(at - slots.begin());
      }
    }
    for (Index v : part.Tets[i])
    {
      part.VertexTet[v] = static_cast<Index>(i);
    }
  }
  part.Points.reserve(nodes.size());
  for (Index v : nodes)
  {
    part.Points.push_back(this->Points[v]);
    local[v] = kNoIndex;
  }
  return part;
}

void TetMesh::GetTetPoints(Index t, Vec3 (&p)[4]) const
{
  for (int i = 0; i < 4; ++i)
  {
    p[i] = this->Points[this->Tets[t][i]];
  }
}

std::string TetMesh::BuildAdjacency(
  const std::function<std::string(Index)>& tetName, const ParallelForFunction& parallelFor)
{
  const std::function<std::string(Index)> name = [&tetName](Index t) {
    return tetName ? tetName(t) : "tet " + std::to_string(t);
  };
  this->Neighbours.assign(4 * this->NumberOfSlots(), kNoIndex);
  this->VertexTet.assign(this->NumberOfPoints(), kNoIndex);
  this->FreeSlots.clear();
  std::string problem = this->IndexNodes(name);
  problem = problem.empty() ? this->MatchFaces(name, parallelFor) : problem;
  return problem.empty() ? this->DuplicateTetsProblem(name) : problem;
}

std::string TetMesh::IndexNodes(const std::function<std::string(Index)>& name)
{
  const Index np = this->NumberOfPoints();
  for (Index t = 0; t < this->NumberOfSlots(); ++t)
  {
    if (!this->Alive[t])
    {
      this->FreeSlots.push_back(t);
      continue;
    }
    const Tet& nodes = this->Tets[t];
    for (int i = 0; i < 4; ++i)
    {
      if (nodes[i] < 0 || nodes[i] >= np)
      {
        return name(t) + " refers to node " + std::to_string(nodes[i]) + ", outside the " + std::to_string(np) + " nodes";
      }
      this->VertexTet[nodes[i]] = t;
    }
    if (RepeatedNode(nodes) != kNoIndex)
    {
      return RepeatedNodeProblem(name(t), RepeatedNode(nodes));
    }
  }
  return {};
}

std::string TetMesh::MatchFaces(const std::function<std::string(Index)>& name, const ParallelForFunction& parallelFor)
{
  const Index np = this->NumberOfPoints();
  // Faces bucketed by their smallest node, each bucket matched by sorting it
  // on the other two nodes (FaceBuckets.h).
  struct FaceEntry
  {
    Index B, C, T, F; // the face's other two nodes, its tet and face there
    bool operator<(const FaceEntry& o) const
    {
      return std::tie(this->B, this->C, this->T, this->F) < std::tie(o.B, o.C, o.T, o.F);
    }
  };
  FaceBuckets<FaceEntry> buckets = BucketFaces<FaceEntry>(
    this->NumberOfSlots(), np, [this](std::int64_t t) { return this->Alive[t] ? &this->Tets[t] : nullptr; },
    [](std::int64_t t, int f, const FaceKeyType& k) { return FaceEntry{ k[1], k[2], Index(t), f }; });
  const std::vector<std::int64_t>& offsets = buckets.Offsets;
  std::vector<FaceEntry>& faces = buckets.Entries;
  // a face of three or more tets: reported for the lowest tet slot (and face)
  // that has one. The buckets are matched in parallel, in fixed chunks of
  // nodes (each writes only the neighbours of its own faces), each chunk's
  // lowest such face kept: the same result on any number of threads.
  struct OverShared
  {
    Index Tet = kNoIndex, Face = 0, Count = 0;
  };
  const std::vector<OverShared> overShared =
    ParallelChunks<OverShared>(parallelFor, np, 4096, [&](std::int64_t firstNode, std::int64_t lastNode) {
      OverShared bad;
      for (Index v = static_cast<Index>(firstNode); v < static_cast<Index>(lastNode); ++v)
      {
        const auto first = faces.begin() + offsets[v], last = faces.begin() + offsets[v + 1];
        std::sort(first, last);
        for (auto run = first; run != last;)
        {
          auto end = run + 1;
          while (end != last && end->B == run->B && end->C == run->C)
          {
            ++end;
          }
          if (end - run == 2)
          {
            const FaceEntry &a = run[0], &b = run[1];
            this->Neighbours[4 * a.T + a.F] = b.T;
            this->Neighbours[4 * b.T + b.F] = a.T;
          }
          else if (end - run > 2 && (bad.Tet == kNoIndex || std::tie(run->T, run->F) < std::tie(bad.Tet, bad.Face)))
          {
            bad = { run->T, run->F, static_cast<Index>(end - run) }; // (sorted: the lowest slot of the run)
          }
          run = end;
        }
      }
      return bad;
    });
  OverShared worst;
  for (const OverShared& bad : overShared)
  {
    if (bad.Tet != kNoIndex && (worst.Tet == kNoIndex || std::tie(bad.Tet, bad.Face) < std::tie(worst.Tet, worst.Face)))
    {
      worst = bad;
    }
  }
  return worst.Tet == kNoIndex
    ? std::string()
    : OverSharedFaceProblem(FaceKey(this->Tets[worst.Tet], worst.Face), name(worst.Tet), worst.Count);
}

std::string TetMesh::DuplicateTetsProblem(const std::function<std::string(Index)>& name) const
{
  for (Index t = 0; t < this->NumberOfSlots(); ++t)
  {
    for (int f = 0; f < 4 && this->Alive[t]; ++f)
    {
      for (int g = f + 1; g < 4; ++g)
      {
        const Index n = this->Neighbours[4 * t + f];
        if (n != kNoIndex && n == this->Neighbours[4 * t + g])
        {
          return name(t) + " and " + name(n) + " have the same four nodes (duplicate tets)";
        }
      }
    }
  }
  return {};
}

void TetMesh::VertexStar(Index v, std::vector<Index>& star, std::vector<char>& mark) const
{
  star.clear();
  const Index start = this->VertexTet[v];
  if (start == kNoIndex)
  {
    return;
  }
  star.push_back(start);
  mark[start] = 1;
  for (std::size_t i = 0; i < star.size(); ++i)
  {
    const Index t = star[i];
    const int lv = LocalIndex(this->Tets[t], v);
    for (int f = 0; f < 4; ++f)
    {
      const Index n = this->Neighbours[4 * t + f];
      if (f != lv && n != kNoIndex && !mark[n])
      {
        mark[n] = 1;
        star.push_back(n);
      }
    }
  }
  for (Index t : star)
  {
    mark[t] = 0;
  }
}

std::vector<Index> TetMesh::VertexStar(Index v) const
{
  std::vector<Index> star;
  std::vector<char> mark(this->NumberOfSlots(), 0);
  this->VertexStar(v, star, mark);
  return star;
}

namespace
{
// The two nodes of tet s other than its local la and lb, ordered so that (a,
// b, c, d) has the orientation of s: an even permutation of its local order
// keeps its sign.
void OtherTwoInOrder(const Tet& s, int la, int lb, Index& c, Index& d)
{
  int others[2], n = 0;
  for (int i = 0; i < 4; ++i)
  {
    if (i != la && i != lb)
    {
      others[n++] = i;
    }
  }
  const int order[4] = { la, lb, others[0], others[1] };
  int inversions = 0;
  for (int i = 0; i < 4; ++i)
  {
    for (int j = i + 1; j < 4; ++j)
    {
      inversions += order[i] > order[j];
    }
  }
  c = s[others[0]];
  d = s[others[1]];
  if (inversions % 2)
  {
    std::swap(c, d);
  }
}
} // namespace

void TetMesh::WalkAcross(Index t, Index back, Index& next, Index& newNode) const
{
  next = this->Neighbours[4 * t + LocalIndex(this->Tets[t], back)];
  if (next == kNoIndex)
  {
    return;
  }
  for (Index v : this->Tets[next])
  {
    if (v != this->Tets[t][0] && v != this->Tets[t][1] && v != this->Tets[t][2] && v != this->Tets[t][3])
    {
      newNode = v;
    }
  }
}

bool TetMesh::GetEdgeRing(Index a, Index b, Index seed, EdgeRing& ring) const
{
  ring.Ring.clear(); // keep the capacity: rings are asked for in hot loops
  ring.Link.clear();
  ring.Closed = false;
  const Tet& s = this->Tets[seed];
  const int la = LocalIndex(s, a), lb = LocalIndex(s, b);
  if (!this->Alive[seed] || la < 0 || lb < 0)
  {
    return false;
  }
  // the link ordered so that (a, b, Link[i], Link[i+1]) has the orientation of the tets
  Index c, d;
  OtherTwoInOrder(s, la, lb, c, d);
  ring.Ring.push_back(seed);
  ring.Link = { c, d };
  Index t = seed, back = c;
  // Around an edge of a valid mesh the walk closes or ends at the boundary; the
  // bound and the new-node check keep a damaged mesh from looping forever.
  const std::size_t limit = static_cast<std::size_t>(this->NumberOfSlots()) + 1;
  while (true)
  {
    Index next, newNode = kNoIndex;
    this->WalkAcross(t, back, next, newNode);
    if (next == kNoIndex)
    {
      break;
    }
    if (newNode == kNoIndex || ring.Ring.size() > limit)
    {
      return false;
    }
    if (next == seed)
    {
      ring.Closed = true;
      ring.Link.pop_back(); // the last new node is Link[0] again
      return true;
    }
    ring.Ring.push_back(next);
    ring.Link.push_back(newNode);
    back = ring.Link[ring.Link.size() - 2];
    t = next;
  }
  // Open ring: walk the other way from the seed, prepending.
  t = seed;
  back = d;
  while (true)
  {
    Index next, newNode = kNoIndex;
    this->WalkAcross(t, back, next, newNode);
    if (next == kNoIndex)
    {
      break;
    }
    if (newNode == kNoIndex || next == seed || ring.Ring.size() > limit)
    {
      return false;
    }
    ring.Ring.insert(ring.Ring.begin(), next);
    ring.Link.insert(ring.Link.begin(), newNode);
    back = ring.Link[1];
    t = next;
  }
  return true;
}

void TetMesh::KeepTetsOnly()
{
  std::vector<Vec3>().swap(this->Points);
  std::vector<Index>().swap(this->Neighbours);
  std::vector<Index>().swap(this->VertexTet);
}

Index TetMesh::AddPoint(const Vec3& p)
{
  this->Points.push_back(p);
  this->VertexTet.push_back(kNoIndex);
  return this->NumberOfPoints() - 1;
}

Index TetMesh::AddTet(const Tet& nodes)
{
  Index t;
  if (!this->FreeSlots.empty())
  {
    t = this->FreeSlots.back();
    this->FreeSlots.pop_back();
    this->Tets[t] = nodes;
    this->Alive[t] = 1;
  }
  else
  {
    t = this->NumberOfSlots();
    this->Tets.push_back(nodes);
    this->Alive.push_back(1);
    this->Neighbours.insert(this->Neighbours.end(), 4, kNoIndex);
  }
  std::fill_n(this->Neighbours.begin() + 4 * t, 4, kNoIndex);
  return t;
}

void TetMesh::RemoveTet(Index t)
{
  this->Alive[t] = 0;
  std::fill_n(this->Neighbours.begin() + 4 * t, 4, kNoIndex);
  this->FreeSlots.push_back(t);
}

namespace
{
bool InCavity(const std::vector<Index>& cavity, Index t)
{
  return std::find(cavity.begin(), cavity.end(), t) != cavity.end();
}

// The faces of a cavity edit (ReplaceTets' scratch, one set per thread).
// Sorted vectors, not hash maps: a cavity has a few dozen faces, and this runs
// for every change and every try of one.
struct CavityFaces
{
  std::vector<std::pair<FaceKeyType, Index>> Outer; ///< the cavity's outer faces, the tet behind (kNoIndex: boundary)
  std::vector<std::pair<FaceKeyType, Index>> Faces; ///< (face, 4 t + f) of the new tets, t counted in `added`
  std::vector<FaceKeyType> Interior;                ///< the new faces not outer (and the new boundary faces)
  std::vector<Index> Star;
  std::vector<char> Mark; ///< all 0 between uses

  void Gather(const TetMesh& mesh, const std::vector<Index>& cavity, const std::vector<Tet>& added)
  {
    this->Outer.clear();
    for (Index t : cavity)
    {
      for (int f = 0; f < 4; ++f)
      {
        const Index n = mesh.Neighbour(t, f);
        if (n == kNoIndex || !InCavity(cavity, n))
        {
          this->Outer.emplace_back(FaceKey(mesh.Nodes(t), f), n);
        }
      }
    }
    std::sort(this->Outer.begin(), this->Outer.end());
    this->Faces.clear();
    for (std::size_t t = 0; t < added.size(); ++t)
    {
      for (int f = 0; f < 4; ++f)
      {
        this->Faces.emplace_back(FaceKey(added[t], f), static_cast<Index>(4 * t + f));
      }
    }
    std::sort(this->Faces.begin(), this->Faces.end());
  }

  auto OuterFace(const FaceKeyType& key) const
  {
    const auto o =
      std::lower_bound(this->Outer.begin(), this->Outer.end(), std::pair<FaceKeyType, Index>(key, kNoIndex - 1));
    return o != this->Outer.end() && o->first == key ? o : this->Outer.end();
  }

  // Every face of a new tet is an outer face (once) or shared by exactly two
  // new tets, and every outer face is covered (reshapeBoundary: but those of
  // the mesh boundary, and a face of one new tet only is a new boundary face).
  const char* FillProblem(bool reshapeBoundary)
  {
    std::size_t covered = 0, mustCover = this->Outer.size();
    this->Interior.clear();
    for (std::size_t i = 0; i < this->Faces.size();)
    {
      std::size_t j = i;
      while (j < this->Faces.size() && this->Faces[j].first == this->Faces[i].first)
      {
        ++j;
      }
      const auto o = this->OuterFace(this->Faces[i].first);
      const bool isOuter = o != this->Outer.end();
      const bool newBoundary = reshapeBoundary && !isOuter && j - i == 1;
      if (j - i != (isOuter ? 1u : 2u) && !newBoundary)
      {
        return "the new tets do not fill the cavity conformingly";
      }
      covered += isOuter && (!reshapeBoundary || o->second != kNoIndex);
      if (!isOuter)
      {
        this->Interior.push_back(this->Faces[i].first);
      }
      i = j;
    }
    if (reshapeBoundary)
    {
      mustCover =
        std::count_if(this->Outer.begin(), this->Outer.end(), [](const auto& o) { return o.second != kNoIndex; });
    }
    return covered != mustCover ? "the new tets do not cover the cavity boundary" : nullptr;
  }

  // The checks only a tangled mesh can fail (after FillProblem).
  const char* TangleProblem(const TetMesh& mesh, const std::vector<Index>& cavity, const std::vector<Tet>& added)
  {
    // A face shared by two new tets that the mesh has already outside the
    // cavity would be shared by three tets. (Walked around its largest node:
    // a node a split makes has no tets yet.)
    this->Mark.resize(mesh.NumberOfSlots(), 0);
    for (const FaceKeyType& key : this->Interior)
    {
      mesh.VertexStar(key[2], this->Star, this->Mark);
      for (Index t : this->Star)
      {
        const Tet& n = mesh.Nodes(t);
        if (std::find(n.begin(), n.end(), key[0]) != n.end() && std::find(n.begin(), n.end(), key[1]) != n.end() &&
          !InCavity(cavity, t))
        {
          return "a new face is a face of a tet outside the cavity";
        }
      }
    }
    // Faces can match while whole tets repeat: no new tet may have the nodes
    // of another new tet or of a tet next to the cavity.
    std::vector<Tet> sorted;
    for (const Tet& nodes : added)
    {
      Tet k = nodes;
      std::sort(k.begin(), k.end());
      sorted.push_back(k);
      for (int f = 0; f < 4; ++f)
      {
        const auto o = this->OuterFace(FaceKey(nodes, f));
        if (o != this->Outer.end() && o->second != kNoIndex)
        {
          Tet m = mesh.Nodes(o->second);
          std::sort(m.begin(), m.end());
          if (m == k)
          {
            return "a new tet repeats a neighbouring tet";
          }
        }
      }
    }
    std::sort(sorted.begin(), sorted.end());
    return std::adjacent_find(sorted.begin(), sorted.end()) != sorted.end() ? "two new tets have the same nodes"
                                                                            : nullptr;
  }
};
} // namespace

std::vector<Index> TetMesh::ReplaceTets(const std::vector<Index>& cavity, const std::vector<Tet>& added,
  bool untangled, std::string* why, bool reshapeBoundary)
{
  // Checked before anything changes.
  static const ScratchSlot<CavityFaces> slot;
  CavityFaces& faces = slot.Get();
  faces.Gather(*this, cavity, added);
  const char* problem = faces.FillProblem(reshapeBoundary);
  problem = problem || untangled ? problem : faces.TangleProblem(*this, cavity, added);
  if (problem)
  {
    if (why)
    {
      *why = problem;
    }
    return {};
  }
  std::vector<Index> cavityNodes;
  for (Index t : cavity)
  {
    cavityNodes.insert(cavityNodes.end(), this->Tets[t].begin(), this->Tets[t].end());
    this->RemoveTet(t);
  }
  std::vector<Index> slots;
  for (const Tet& nodes : added)
  {
    const Index t = this->AddTet(nodes);
    slots.push_back(t);
    for (Index v : nodes)
    {
      this->VertexTet[v] = t;
    }
  }
  this->Glue(faces.Faces, faces.Outer, slots);
  for (Index v : cavityNodes)
  {
    const Index t = this->VertexTet[v];
    if (t != kNoIndex && (!this->Alive[t] || LocalIndex(this->Tets[t], v) < 0))
    {
      this->VertexTet[v] = kNoIndex; // no tet uses v any more
    }
  }
  return slots;
}

void TetMesh::Glue(const std::vector<std::pair<FaceKeyType, Index>>& faces,
  const std::vector<std::pair<FaceKeyType, Index>>& outer, const std::vector<Index>& slots)
{
  // an outer face to the tet behind it, an interior one to the other new tet
  // with it (its neighbour in the sorted faces)
  for (std::size_t i = 0; i < faces.size(); ++i)
  {
    const Index t = slots[faces[i].second / 4], f = faces[i].second % 4;
    const auto o = std::lower_bound(outer.begin(), outer.end(), std::pair<FaceKeyType, Index>(faces[i].first, kNoIndex - 1));
    if (o != outer.end() && o->first == faces[i].first)
    {
      const Index n = o->second;
      this->Neighbours[4 * t + f] = n;
      if (n != kNoIndex)
      {
        for (int g = 0; g < 4; ++g)
        {
          if (FaceKey(this->Tets[n], g) == faces[i].first)
          {
            this->Neighbours[4 * n + g] = t;
          }
        }
      }
    }
    else if (i + 1 < faces.size() && faces[i + 1].first == faces[i].first)
    {
      const Index u = slots[faces[i + 1].second / 4], g = faces[i + 1].second % 4;
      this->Neighbours[4 * t + f] = u;
      this->Neighbours[4 * u + g] = t;
      ++i;
    }
  }
}

std::string TetMesh::CheckAdjacency() const
{
  for (Index t = 0; t < this->NumberOfSlots(); ++t)
  {
    if (!this->Alive[t])
    {
      continue;
    }
    for (int f = 0; f < 4; ++f)
    {
      const Index n = this->Neighbours[4 * t + f];
      if (n == kNoIndex)
      {
        continue;
      }
      if (!this->Alive[n])
      {
        return "tet " + std::to_string(t) + " points to removed tet " + std::to_string(n);
      }
      const auto key = FaceKey(this->Tets[t], f);
      bool back = false;
      for (int g = 0; g < 4; ++g)
      {
        back |= FaceKey(this->Tets[n], g) == key && this->Neighbours[4 * n + g] == t;
      }
      if (!back)
      {
        return "tets " + std::to_string(t) + " and " + std::to_string(n) +
          " are not mutual neighbours across a shared face";
      }
    }
    for (Index v : this->Tets[t])
    {
      const Index vt = this->VertexTet[v];
      if (vt == kNoIndex || !this->Alive[vt] || LocalIndex(this->Tets[vt], v) < 0)
      {
        return "node " + std::to_string(v) + " has no valid incident tet";
      }
    }
  }
  return {};
}

std::string TetMesh::CheckOrientation() const
{
  // the face's nodes in its outward turn, starting at the smallest
  const auto turn = [this](Index t, int f) {
    std::array<Index, 3> n{};
    for (int k = 0; k < 3; ++k)
    {
      n[k] = this->Tets[t][kTetFaces[f][k]];
    }
    std::rotate(n.begin(), std::min_element(n.begin(), n.end()), n.end());
    return n;
  };
  const auto positive = [this](Index t) {
    const Tet& n = this->Tets[t];
    return Orient3D(this->Points[n[0]], this->Points[n[1]], this->Points[n[2]], this->Points[n[3]]) > 0;
  };
  for (Index t = 0; t < this->NumberOfSlots(); ++t)
  {
    for (int f = 0; f < 4 && this->Alive[t] && positive(t); ++f)
    {
      const Index n = this->Neighbours[4 * t + f];
      if (n == kNoIndex || n < t || !positive(n))
      {
        continue;
      }
      const std::array<Index, 3> mine = turn(t, f);
      const std::array<Index, 3> reversed = { mine[0], mine[2], mine[1] };
      bool opposite = false;
      for (int g = 0; g < 4; ++g)
      {
        opposite |= this->Neighbours[4 * n + g] == t && turn(n, g) == reversed;
      }
      if (!opposite)
      {
        return "positive tets " + std::to_string(t) + " and " + std::to_string(n) + " overlap: their shared face turns alike";
      }
    }
  }
  return {};
}

void CheckMeshInDebug([[maybe_unused]] const TetMesh& mesh, [[maybe_unused]] const char* after)
{
#ifndef NDEBUG
  std::string problem = mesh.CheckAdjacency();
  problem = problem.empty() ? mesh.CheckOrientation() : problem;
  if (!problem.empty())
  {
    std::fprintf(stderr, "LocalRemesh: the mesh after %s is broken: %s\n", after, problem.c_str());
    std::abort();
  }
#endif
}
} // namespace localremesh
