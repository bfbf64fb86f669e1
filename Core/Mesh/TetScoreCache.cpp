#include "Mesh/TetScoreCache.h"

namespace localremesh
{
bool TetScoreCache::Serves(const TetMesh& mesh, const ClassificationThresholds& thresholds) const
{
  const ClassificationThresholds& t = this->Thresholds;
  return this->Tracks && &mesh == this->Mesh && thresholds.SE == t.SE && thresholds.NE == t.NE && thresholds.EAS == t.EAS &&
    thresholds.EE == t.EE;
}

void TetScoreCache::Resize(Index slots)
{
  if (slots <= static_cast<Index>(this->Known.size()))
  {
    return;
  }
  this->Known.resize(slots, 0);
  this->Quality.resize(slots, 0.0);
  if (this->Tracks)
  {
    this->Nodes.resize(slots, Tet{ kNoIndex, kNoIndex, kNoIndex, kNoIndex });
    this->Type.resize(slots, NotATet);
    this->EAS.resize(slots, 0.0);
    this->Dihedral.resize(slots, 0.0);
  }
}

void TetScoreCache::Sync()
{
  const TetMesh& mesh = *this->Mesh;
  if (!this->Tracks)
  {
    this->Resize(mesh.NumberOfSlots());
    return;
  }
  std::vector<char> moved(mesh.NumberOfPoints(), 1);
  for (Index v = 0; v < std::min(mesh.NumberOfPoints(), static_cast<Index>(this->Points.size())); ++v)
  {
    moved[v] = mesh.Point(v) != this->Points[v];
  }
  this->Points = mesh.GetPoints();
  this->Resize(mesh.NumberOfSlots());
  for (Index t = 0; t < mesh.NumberOfSlots(); ++t)
  {
    const Tet& n = mesh.Nodes(t);
    if (!mesh.IsAlive(t) || n != this->Nodes[t] || moved[n[0]] || moved[n[1]] || moved[n[2]] || moved[n[3]])
    {
      this->Nodes[t] = n;
      this->Known[t] = 0;
    }
  }
}

void TetScoreCache::Renew(Index t)
{
  this->Resize(this->Mesh->NumberOfSlots());
  if (this->Tracks)
  {
    this->Nodes[t] = this->Mesh->Nodes(t);
  }
  this->Known[t] = 0;
}
} // namespace localremesh
