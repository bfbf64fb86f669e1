#include "vtkLocalRemeshConversion.h"

#include "vtkDataArray.h"
#include "vtkPointSet.h"
#include "vtkPoints.h"

#include <cmath>

namespace vtkLocalRemeshConversion
{
bool CopyPoints(vtkPointSet* input, std::vector<localremesh::Vec3>& points, std::string& error)
{
  const vtkIdType n = input->GetNumberOfPoints();
  points.resize(n);
  vtkIdType bad = 0, firstBad = -1;
  for (vtkIdType i = 0; i < n; ++i)
  {
    input->GetPoint(i, points[i].data());
    if (!std::isfinite(points[i][0]) || !std::isfinite(points[i][1]) ||
      !std::isfinite(points[i][2]))
    {
      if (bad++ == 0)
      {
        firstBad = i;
      }
    }
  }
  if (bad)
  {
    error = std::to_string(bad) + " point(s) have NaN or infinite coordinates (the first is point " +
      std::to_string(firstBad) + "); fix the input mesh before computing its quality";
    return false;
  }
  return true;
}
}
