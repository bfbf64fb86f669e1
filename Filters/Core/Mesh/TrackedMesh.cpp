#include "Mesh/TrackedMesh.h"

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
}
} // namespace localremesh
