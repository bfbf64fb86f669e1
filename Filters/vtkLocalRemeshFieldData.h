// Small helpers that record what a stage did as field data arrays.
#ifndef vtkLocalRemeshFieldData_h
#define vtkLocalRemeshFieldData_h

#include <cstdint>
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
}

#endif
