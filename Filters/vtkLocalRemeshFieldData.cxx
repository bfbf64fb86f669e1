#include "vtkLocalRemeshFieldData.h"

#include "vtkDoubleArray.h"
#include "vtkFieldData.h"
#include "vtkIdTypeArray.h"
#include "vtkNew.h"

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
}
