#include "Mesh/MeshLocks.h"

namespace localremesh
{
std::function<bool(const FaceKeyType&)> FreeBoundaryFaces(const FaceSet& nonTetFaces)
{
  return [&nonTetFaces](const FaceKeyType& face) { return nonTetFaces.count(face) == 0; };
}

MeshLocks ComputeLocks(
  const TetMesh& mesh, const std::vector<std::int64_t>& regions, const FaceSet& nonTetFaces)
{
  MeshLocks locks;
  locks.Faces.assign(4 * mesh.NumberOfSlots(), FaceKind::Interior);
  locks.LockedPoints.assign(mesh.NumberOfPoints(), 0);
  for (Index t = 0; t < mesh.NumberOfSlots(); ++t)
  {
    if (!mesh.IsAlive(t))
    {
      continue;
    }
    for (int f = 0; f < 4; ++f)
    {
      const Index n = mesh.Neighbour(t, f);
      FaceKind kind = FaceKind::Interior;
      if (n == kNoIndex)
      {
        kind = nonTetFaces.count(FaceKey(mesh.Nodes(t), f)) ? FaceKind::NonTetInterface
                                                            : FaceKind::Boundary;
      }
      else if (!regions.empty() && regions[t] != regions[n])
      {
        kind = FaceKind::RegionInterface;
      }
      locks.Faces[4 * t + f] = kind;
      if (kind == FaceKind::Interior)
      {
        continue;
      }
      if (n == kNoIndex || t < n)
      {
        ++locks.NumberOfLockedFaces[static_cast<int>(kind)];
      }
      for (int i = 0; i < 4; ++i)
      {
        if (i != f)
        {
          locks.LockedPoints[mesh.Nodes(t)[i]] = 1;
        }
      }
    }
  }
  return locks;
}

LockedFaceSet::LockedFaceSet(const TetMesh& mesh, const MeshLocks& locks)
  : Points(locks.LockedPoints)
{
  for (Index t = 0; t < mesh.NumberOfSlots(); ++t)
  {
    for (int f = 0; f < 4 && mesh.IsAlive(t); ++f)
    {
      if (locks.IsLocked(t, f))
      {
        const FaceKeyType key = FaceKey(mesh.Nodes(t), f);
        this->Faces.push_back(key);
        this->Edges.push_back({ key[0], key[1] });
        this->Edges.push_back({ key[0], key[2] });
        this->Edges.push_back({ key[1], key[2] });
      }
    }
  }
  SortUnique(this->Faces);
  SortUnique(this->Edges);
}
} // namespace localremesh
