#include "Api/InputProblems.h"

#include "Quality/TetQuality.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <sstream>

namespace localremesh
{
namespace api
{
std::string PointsProblem(const std::vector<Vec3>& points)
{
  std::int64_t bad = 0, firstBad = -1;
  double largest = 0.0, low[3] = { 0, 0, 0 }, high[3] = { 0, 0, 0 };
  const std::int64_t n = static_cast<std::int64_t>(points.size());
  for (std::int64_t i = 0; i < n; ++i)
  {
    const Vec3& p = points[i];
    if (!std::isfinite(p[0]) || !std::isfinite(p[1]) || !std::isfinite(p[2]))
    {
      if (bad++ == 0)
      {
        firstBad = i;
      }
      continue;
    }
    for (int c = 0; c < 3; ++c)
    {
      low[c] = i ? std::min(low[c], p[c]) : p[c];
      high[c] = i ? std::max(high[c], p[c]) : p[c];
      largest = std::max(largest, std::abs(p[c]));
    }
  }
  if (bad)
  {
    return std::to_string(bad) + " point(s) have NaN or infinite coordinates (the first is point " +
      std::to_string(firstBad) + "); fix the input mesh first";
  }
  const double extent = std::max({ high[0] - low[0], high[1] - low[1], high[2] - low[2] });
  if (largest > kLargestCoordinate || (n > 1 && extent < kSmallestMeshExtent))
  {
    std::ostringstream text;
    text << "the coordinates reach " << largest << " and the mesh spans " << extent
         << ": the quality measures hold for coordinates up to " << kLargestCoordinate
         << " and meshes spanning at least " << kSmallestMeshExtent
         << "; scale the mesh (Transform) into that range";
    return text.str();
  }
  return {};
}

std::string SizeProblem(std::int64_t points, std::int64_t cells)
{
  constexpr std::int64_t largest = std::numeric_limits<std::int32_t>::max() / 4;
  if (points > largest || cells > largest)
  {
    return "the mesh has more than " + std::to_string(largest) + " points or cells, the most the " +
      "remeshing core handles";
  }
  return {};
}

std::string ConnectivityProblem(std::int64_t lowest, std::int64_t highest, std::int64_t points)
{
  if (lowest < 0 || highest >= points)
  {
    return "the cells refer to point ids from " + std::to_string(lowest) + " to " + std::to_string(highest) +
      " but the grid has " + std::to_string(points) + " points";
  }
  return {};
}

std::string NotAMeshProblem(const std::string& problem)
{
  return problem.empty() ? problem : "the tetrahedra do not form a valid mesh: " + problem;
}

std::string RegionArrayProblem(const std::string& name)
{
  return "the region array '" + name + "' is not a one-component cell array of the input";
}

std::string NoDisplacementArrayProblem(const std::string& name)
{
  return name.empty() ? "No DisplacementArray chosen: pick the point array of prescribed displacements"
                      : "The input has no point array '" + name + "' (DisplacementArray)";
}

std::string DisplacementNotPointsProblem(const std::string& name)
{
  return "DisplacementArray '" + name + "' is not a point array";
}

std::string DisplacementComponentsProblem(const std::string& name, int components)
{
  return components == 3 ? std::string()
                         : "DisplacementArray '" + name + "' has " + std::to_string(components) +
      " component(s); a displacement needs 3";
}

std::string DisplacementValuesProblem(const std::string& name, std::int64_t bad, std::int64_t first)
{
  return bad == 0 ? std::string()
                  : std::to_string(bad) + " prescribed node(s) have NaN or infinite values in DisplacementArray '" +
      name + "' (the first is point " + std::to_string(first) + ")";
}

std::string CheckDisplacements(const std::string& name, const std::vector<char>& prescribed,
  const std::vector<char>& used, std::vector<Vec3>& displacement)
{
  std::int64_t bad = 0, first = -1;
  for (std::size_t v = 0; v < displacement.size(); ++v)
  {
    Vec3& d = displacement[v];
    if (prescribed[v] && !(std::isfinite(d[0]) && std::isfinite(d[1]) && std::isfinite(d[2])))
    {
      if (!used[v])
      {
        d = { 0, 0, 0 }; // a point of no cell: nothing to move
      }
      else if (bad++ == 0)
      {
        first = std::int64_t(v);
      }
    }
  }
  return DisplacementValuesProblem(name, bad, first);
}

std::string SizeArrayProblem(const std::string& name)
{
  return "SizeArray '" + name + "' is not a one-component point array of the input";
}

std::string SizeValueProblem(const std::string& name, std::int64_t point)
{
  return "SizeArray '" + name + "' has a value that is not a positive number at point " + std::to_string(point) +
    ": every node of a tet needs a target edge length";
}

std::string CheckTargetSizes(const std::string& name, const TetMesh& mesh, const std::vector<double>& size)
{
  for (Index v = 0; v < mesh.NumberOfPoints(); ++v)
  {
    if (mesh.IncidentTet(v) != kNoIndex && !(std::isfinite(size[v]) && size[v] > 0.0))
    {
      return SizeValueProblem(name, v);
    }
  }
  return {};
}

std::string SizeBandProblem(double splitAbove, double collapseBelow)
{
  if (splitAbove >= 2.0 * collapseBelow)
  {
    return {};
  }
  std::ostringstream text;
  text << "SplitAbove (" << splitAbove << ") must be at least twice CollapseBelow (" << collapseBelow
       << "): otherwise the halves of a split edge are collapsed again";
  return text.str();
}
} // namespace api
} // namespace localremesh
