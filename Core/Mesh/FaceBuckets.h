// The faces of a set of tets bucketed by their smallest node: a counting sort
// in O(n), after which each bucket (a few dozen faces) is matched on its own by
// sorting it. How the adjacency is built and how conformity is checked.
#pragma once

#include "Mesh/TetMesh.h"

#include <cstdint>
#include <vector>

namespace localremesh
{
template <typename Entry>
struct FaceBuckets
{
  std::vector<std::int64_t> Offsets; ///< bucket v: Entries[Offsets[v], Offsets[v + 1])
  std::vector<Entry> Entries;
};

/// The faces of tets 0..numberOfTets-1: `tetAt(t)` is a pointer to tet t's
/// nodes (below numberOfPoints), or null to leave the tet out; `entry(t, f,
/// key)` is the entry of its face f, whose FaceKey is `key`.
template <typename Entry, typename TetAt, typename MakeEntry>
FaceBuckets<Entry> BucketFaces(std::int64_t numberOfTets, Index numberOfPoints, TetAt tetAt, MakeEntry entry)
{
  FaceBuckets<Entry> buckets;
  buckets.Offsets.assign(std::size_t(numberOfPoints) + 1, 0);
  for (std::int64_t t = 0; t < numberOfTets; ++t)
  {
    if (const Tet* nodes = tetAt(t))
    {
      for (int f = 0; f < 4; ++f)
      {
        ++buckets.Offsets[FaceKey(*nodes, f)[0] + 1];
      }
    }
  }
  for (Index v = 0; v < numberOfPoints; ++v)
  {
    buckets.Offsets[v + 1] += buckets.Offsets[v];
  }
  buckets.Entries.resize(std::size_t(buckets.Offsets.back()));
  std::vector<std::int64_t> fill(buckets.Offsets.begin(), buckets.Offsets.end() - 1);
  for (std::int64_t t = 0; t < numberOfTets; ++t)
  {
    if (const Tet* nodes = tetAt(t))
    {
      for (int f = 0; f < 4; ++f)
      {
        const FaceKeyType key = FaceKey(*nodes, f);
        buckets.Entries[fill[key[0]]++] = entry(t, f, key);
      }
    }
  }
  return buckets;
}

/// The first node a tet repeats, or kNoIndex.
inline Index RepeatedNode(const Tet& t)
{
  for (int i = 0; i < 4; ++i)
  {
    for (int j = i + 1; j < 4; ++j)
    {
      if (t[i] == t[j])
      {
        return t[i];
      }
    }
  }
  return kNoIndex;
}
} // namespace localremesh
