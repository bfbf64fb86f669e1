// Small helpers that record what a stage did as field data arrays.
#ifndef vtkLocalRemeshFieldData_h
#define vtkLocalRemeshFieldData_h

#include <array>
#include <cstdint>
#include <string>
#include <initializer_list>
#include <vector>

class vtkFieldData;

namespace vtkLocalRemeshFieldData
{
/// One tuple with named components, e.g. ("Volume", {"Before", "After"}, {v0, v1}).
void AddTuple(vtkFieldData* fd, const char* name, std::initializer_list<const char*> components,
  const std::vector<double>& values);
/// One integer per tuple (a histogram or a list of counts).
void AddCounts(vtkFieldData* fd, const char* name, const std::vector<std::int64_t>& values);
/// What degenerate removal did (arrays indexed by Type 1-4, RepairKind): the
/// arrays DegenerateFound, DegenerateRepaired, DegenerateLeft (Type I-IV), the
/// reasons Left* and RepairsByMethod. Returns the warning to give when
/// degenerate tets are left (empty when none).
std::string AddRemovalCounts(vtkFieldData* fd, const std::array<std::int64_t, 5>& found,
  const std::array<std::int64_t, 5>& repaired, const std::array<std::int64_t, 5>& left,
  const std::array<std::array<std::int64_t, 6>, 5>& leftBecause, const std::array<std::int64_t, 7>& made);
}

#endif
