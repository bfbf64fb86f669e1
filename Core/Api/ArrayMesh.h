// The public way in for a solver's own process (C++ or Python, no VTK, no
// ParaView): a tetrahedral mesh as plain arrays with the data it carries, and
// what a stage says about its run. The stages (Api/Stages.h) take one and give
// a new one, as the ParaView filters take and give a vtkUnstructuredGrid.
#pragma once

#include "Api/StageRecords.h"
#include "Base/Vec3.h"

#include <array>
#include <cstdint>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

namespace localremesh
{
namespace api
{
/// A named point or cell array: Components values per tuple, tuple-major, held
/// as doubles. Integral (an integer type in the caller's hands) is rounded where
/// a new node interpolates it, as VTK rounds integer arrays.
struct DataArray
{
  std::string Name;
  int Components = 1;
  bool Integral = false;
  std::vector<double> Values;

  std::size_t Tuples() const { return this->Components > 0 ? this->Values.size() / this->Components : 0; }
};

struct LOCALREMESH_API ArrayMesh
{
  std::vector<Vec3> Points;
  std::vector<std::array<std::int64_t, 4>> Tets; ///< point ids, positive orientation as VTK's
  /// Per tet (empty: one region): the interfaces between regions never change.
  std::vector<std::int64_t> Regions;
  std::vector<DataArray> PointData; ///< a tuple per point
  std::vector<DataArray> CellData;  ///< a tuple per tet
  /// Per tet, the reconnection sweep's memory (Reconnect/SweepMemory.h; the
  /// filters' cell array SweepMemory): empty for none.
  std::vector<std::uint64_t> SweepMemory;
  Summary Report;                   ///< the last stage's

  const DataArray* FindPointArray(const std::string& name) const;
  const DataArray* FindCellArray(const std::string& name) const;
  /// Adds or replaces the array of that name.
  void SetPointArray(DataArray array);
  void SetCellArray(DataArray array);
  const SummaryEntry* FindSummary(const std::string& name) const;
};

/// Bad input, with the words of the ParaView filter's error.
class LOCALREMESH_API InputError : public std::runtime_error
{
public:
  using std::runtime_error::runtime_error;
};
} // namespace api
} // namespace localremesh
