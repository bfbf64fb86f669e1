// Conversions between VTK data and the VTK-free core, shared by the filters.
#ifndef vtkLocalRemeshConversion_h
#define vtkLocalRemeshConversion_h

#include "Vec3.h"

#include <string>
#include <vector>

class vtkPointSet;

namespace vtkLocalRemeshConversion
{
/// Copies the points as doubles. Returns false and describes the problem in
/// `error` when a coordinate is NaN or infinite.
bool CopyPoints(vtkPointSet* input, std::vector<localremesh::Vec3>& points, std::string& error);
}

#endif
