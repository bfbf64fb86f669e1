#include "vtkLocalRemeshFieldData.h"

#include "vtkDoubleArray.h"
#include "vtkFieldData.h"
#include "vtkIdTypeArray.h"
#include "vtkNew.h"

#include <sstream>

namespace vtkLocalRemeshFieldData
{
void AddTuple(vtkFieldData* fd, const char* name, std::initializer_list<const char*> components,
  const std::vector<double>& values)
{
  vtkNew<vtkDoubleArray> array;
  array->SetName(name);
  array->SetNumberOfComponents(static_cast<int>(components.size()));
  int i = 0;
  for (const char* c : components)
  {
    array->SetComponentName(i++, c);
  }
  array->InsertNextTuple(values.data());
  fd->AddArray(array);
}

void AddCounts(vtkFieldData* fd, const char* name, const std::vector<std::int64_t>& values)
{
  vtkNew<vtkIdTypeArray> array;
  array->SetName(name);
  for (auto v : values)
  {
    array->InsertNextValue(v);
  }
  fd->AddArray(array);
}

std::string AddRemovalCounts(vtkFieldData* fd, const std::array<std::int64_t, 5>& found,
  const std::array<std::int64_t, 5>& repaired, const std::array<std::int64_t, 5>& left,
  const std::array<std::array<std::int64_t, 6>, 5>& leftBecause, const std::array<std::int64_t, 7>& made)
{
  auto byType = [](const std::array<std::int64_t, 5>& counts) {
    return std::vector<std::int64_t>{ counts[1], counts[2], counts[3], counts[4] };
  };
  AddCounts(fd, "DegenerateFound", byType(found));
  AddCounts(fd, "DegenerateRepaired", byType(repaired));
  AddCounts(fd, "DegenerateLeft", byType(left));
  // in the order of RepairRefusal
  const char* reasons[6] = { "LeftNotTried", "LeftNoRepairApplies", "LeftLocked", "LeftNotConforming",
    "LeftWouldInvert", "LeftWouldLowerQuality" };
  for (int why = 0; why < 6; ++why)
  {
    std::array<std::int64_t, 5> counts{};
    for (int type = 1; type <= 4; ++type)
    {
      counts[type] = leftBecause[type][why];
    }
    AddCounts(fd, reasons[why], byType(counts));
  }
  // Type I-IV's repairs, then moves, then insertions
  AddCounts(fd, "RepairsByMethod", { made[1], made[2], made[3], made[4], made[5], made[6] });
  const std::int64_t total = left[1] + left[2] + left[3] + left[4];
  if (total == 0)
  {
    return {};
  }
  std::ostringstream text;
  text << total << " degenerate tet(s) left (Type I-IV: " << left[1] << ", " << left[2] << ", " << left[3]
       << ", " << left[4] << "); why the last repair failed for each type is in the field data arrays Left*";
  return text.str();
}
}
