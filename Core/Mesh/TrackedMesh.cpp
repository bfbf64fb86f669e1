#include "Mesh/TrackedMesh.h"

#include <cstdint>
#include <numeric>

namespace localremesh
{
void TrackedMesh::StartTracking()
{
  this->Origin.resize(this->Mesh.NumberOfSlots());
  std::iota(this->Origin.begin(), this->Origin.end(), Index(0));
  this->Kind.assign(this->Mesh.NumberOfSlots(), 0);
  this->Events.clear();
  this->Deleted.clear();
  this->Made.clear();
}

std::vector<Index> TrackedMesh::Apply(const CavityEdit& edit, EditKind kind, bool untangled)
{
  // what the new tets inherit, read before the edit frees the slots
  const std::int64_t region = this->Regions.empty() || edit.Parents.empty() ? 0 : this->Regions[edit.Parents.front()];
  std::vector<Index> origin;
  origin.reserve(edit.Parents.size());
  for (Index parent : edit.Parents)
  {
    origin.push_back(this->Origin[parent]);
  }
  const std::vector<Index> slots =
    this->Mesh.ReplaceTets(edit.Removed, edit.Added, untangled, nullptr, edit.ReshapesBoundary);
  if (slots.empty())
  {
    return slots;
  }
  const Index n = this->Mesh.NumberOfSlots();
  this->Origin.resize(n);
  this->CoverSlots();
  if (!this->Regions.empty())
  {
    this->Regions.resize(n);
  }
  for (std::size_t i = 0; i < slots.size(); ++i)
  {
    this->Origin[slots[i]] = origin[i];
    this->Kind[slots[i]] = static_cast<std::uint8_t>(kind);
    if (!this->Regions.empty())
    {
      this->Regions[slots[i]] = region;
    }
  }
  this->Made.insert(this->Made.end(), slots.begin(), slots.end());
  this->Stamps.Edited(this->Mesh, slots);
  return slots;
}
} // namespace localremesh
