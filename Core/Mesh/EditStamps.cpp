#include "Mesh/EditStamps.h"

namespace localremesh
{
void EditStamps::Edited(const TetMesh& mesh, const std::vector<Index>& slots)
{
  ++this->Stamp;
  this->Node.resize(mesh.NumberOfPoints(), 0);
  for (Index t : slots)
  {
    for (Index v : mesh.Nodes(t))
    {
      this->Node[v] = this->Stamp;
    }
  }
}

bool EditStamps::UnchangedSince(const TetMesh& mesh, const std::vector<Index>& slots, std::uint32_t stamp) const
{
  for (Index t : slots)
  {
    for (Index v : mesh.Nodes(t))
    {
      if (this->ChangedSince(v, stamp))
      {
        return false;
      }
    }
  }
  return true;
}
} // namespace localremesh
