#include "Api/ArrayMesh.h"

#include "Api/ArrayConversion.h"
#include "Api/InputProblems.h"

#include <algorithm>
#include <cmath>
#include <numeric>

namespace localremesh
{
namespace api
{
namespace
{
const DataArray* Find(const std::vector<DataArray>& arrays, const std::string& name)
{
  const auto it = std::find_if(arrays.begin(), arrays.end(), [&](const DataArray& a) { return a.Name == name; });
  return it == arrays.end() ? nullptr : &*it;
}

void Set(std::vector<DataArray>& arrays, DataArray array)
{
  const auto it = std::find_if(arrays.begin(), arrays.end(), [&](const DataArray& a) { return a.Name == array.Name; });
  if (it == arrays.end())
  {
    arrays.push_back(std::move(array));
  }
  else
  {
    *it = std::move(array);
  }
}

/// Every array has a tuple per point (per tet).
void CheckArrays(const std::vector<DataArray>& arrays, std::size_t tuples, const char* what)
{
  for (const DataArray& a : arrays)
  {
    if (a.Components < 1 || a.Values.size() != tuples * std::size_t(a.Components))
    {
      throw InputError(std::string("the ") + what + " array '" + a.Name + "' has " + std::to_string(a.Values.size()) +
        " values where " + std::to_string(tuples) + " " + what + "s of " + std::to_string(a.Components) +
        " component(s) need " + std::to_string(tuples * std::size_t(std::max(a.Components, 0))));
    }
  }
}

/// The value VTK stores for an interpolated `value` of an integer array.
double RoundIfIntegral(double value, bool integral)
{
  return integral ? (value >= 0.0 ? std::floor(value + 0.5) : std::ceil(value - 0.5)) : value;
}

/// Point data of every core node, input nodes first: the events replayed in
/// order, each node interpolated from its sources as they were then.
std::vector<DataArray> ReplayPointData(const std::vector<DataArray>& input, std::size_t nodes,
  const std::vector<PointEvent>& events)
{
  std::vector<DataArray> work = input;
  for (DataArray& a : work)
  {
    const int nc = a.Components;
    a.Values.resize(nodes * nc, 0.0);
    for (const PointEvent& e : events)
    {
      for (int c = 0; c < nc; ++c)
      {
        double value = 0.0;
        for (int k = 0; k < e.Source.Size; ++k)
        {
          value += e.Source.Weights[k] * a.Values[std::size_t(e.Source.Nodes[k]) * nc + c];
        }
        a.Values[std::size_t(e.Node) * nc + c] = RoundIfIntegral(value, a.Integral);
      }
    }
  }
  return work;
}

DataArray Integral(const char* name, std::vector<double> values)
{
  return { name, 1, true, std::move(values) };
}
} // namespace

const DataArray* ArrayMesh::FindPointArray(const std::string& name) const
{
  return Find(this->PointData, name);
}

const DataArray* ArrayMesh::FindCellArray(const std::string& name) const
{
  return Find(this->CellData, name);
}

void ArrayMesh::SetPointArray(DataArray array)
{
  Set(this->PointData, std::move(array));
}

void ArrayMesh::SetCellArray(DataArray array)
{
  Set(this->CellData, std::move(array));
}

const SummaryEntry* ArrayMesh::FindSummary(const std::string& name) const
{
  const auto it =
    std::find_if(this->Report.begin(), this->Report.end(), [&](const SummaryEntry& e) { return e.Name == name; });
  return it == this->Report.end() ? nullptr : &*it;
}

TrackedMesh ToCore(const ArrayMesh& mesh, const std::string& regionArray, bool adjacency)
{
  const std::int64_t points = static_cast<std::int64_t>(mesh.Points.size());
  const std::int64_t tets = static_cast<std::int64_t>(mesh.Tets.size());
  std::string problem = SizeProblem(points, tets);
  if (problem.empty())
  {
    problem = PointsProblem(mesh.Points);
  }
  if (problem.empty() && tets > 0)
  {
    std::int64_t low = mesh.Tets[0][0], high = low;
    for (const auto& t : mesh.Tets)
    {
      for (std::int64_t v : t)
      {
        low = std::min(low, v);
        high = std::max(high, v);
      }
    }
    problem = ConnectivityProblem(low, high, points);
  }
  if (!problem.empty())
  {
    throw InputError(problem);
  }
  CheckArrays(mesh.PointData, mesh.Points.size(), "point");
  CheckArrays(mesh.CellData, mesh.Tets.size(), "cell");
  TrackedMesh in;
  if (!regionArray.empty() && regionArray != "(none)")
  {
    const DataArray* regions = mesh.FindCellArray(regionArray);
    if (!regions || regions->Components != 1)
    {
      throw InputError(RegionArrayProblem(regionArray));
    }
    in.Regions.reserve(mesh.Tets.size());
    for (double r : regions->Values)
    {
      in.Regions.push_back(std::llround(r));
    }
  }
  else if (!mesh.Regions.empty())
  {
    if (mesh.Regions.size() != mesh.Tets.size())
    {
      throw InputError("the regions have " + std::to_string(mesh.Regions.size()) + " values for " +
        std::to_string(mesh.Tets.size()) + " tets");
    }
    in.Regions = mesh.Regions;
  }
  if (!mesh.SweepMemory.empty() && mesh.SweepMemory.size() != mesh.Tets.size())
  {
    throw InputError("the sweep memory has " + std::to_string(mesh.SweepMemory.size()) + " values for " +
      std::to_string(mesh.Tets.size()) + " tets");
  }
  std::vector<Tet> cells(mesh.Tets.size());
  std::transform(mesh.Tets.begin(), mesh.Tets.end(), cells.begin(), [](const std::array<std::int64_t, 4>& t) {
    return Tet{ Index(t[0]), Index(t[1]), Index(t[2]), Index(t[3]) };
  });
  in.Mesh = TetMesh(mesh.Points, std::move(cells));
  in.StartTracking();
  if (adjacency)
  {
    BuildAdjacency(in);
  }
  return in;
}

void BuildAdjacency(TrackedMesh& in)
{
  const std::string problem = NotAMeshProblem(in.Mesh.BuildAdjacency([](Index t) { return "cell " + std::to_string(t); }));
  if (!problem.empty())
  {
    throw InputError(problem);
  }
}

std::vector<Index> WriteTets(const ArrayMesh& input, const TrackedMesh& in, const std::vector<Index>* pointMap,
  ArrayMesh& out)
{
  const std::vector<Index>& origin = in.Origin;
  const TetMesh& mesh = in.Mesh;
  std::vector<Index> slots, from;
  std::vector<char> written(mesh.NumberOfSlots(), 0);
  for (Index s = 0; s < static_cast<Index>(input.Tets.size()); ++s)
  {
    const Tet& n = mesh.Nodes(s);
    const auto& t = input.Tets[s];
    if (mesh.IsAlive(s) && n[0] == t[0] && n[1] == t[1] && n[2] == t[2] && n[3] == t[3])
    {
      slots.push_back(s);
      from.push_back(s);
      written[s] = 1;
    }
  }
  for (Index s = 0; s < mesh.NumberOfSlots(); ++s)
  {
    if (mesh.IsAlive(s) && !written[s])
    {
      slots.push_back(s);
      from.push_back(origin[s]);
    }
  }
  const auto map = [pointMap](Index v) { return std::int64_t(pointMap ? (*pointMap)[v] : v); };
  out.Tets.clear();
  out.Regions.clear();
  for (Index s : slots)
  {
    const Tet& n = mesh.Nodes(s);
    out.Tets.push_back({ map(n[0]), map(n[1]), map(n[2]), map(n[3]) });
    if (!input.Regions.empty())
    {
      out.Regions.push_back(in.Regions[s]);
    }
  }
  out.CellData.clear();
  for (const DataArray& a : input.CellData)
  {
    DataArray o{ a.Name, a.Components, a.Integral, {} };
    o.Values.reserve(from.size() * a.Components);
    for (Index c : from)
    {
      o.Values.insert(o.Values.end(), a.Values.begin() + std::size_t(c) * a.Components,
        a.Values.begin() + std::size_t(c + 1) * a.Components);
    }
    out.CellData.push_back(std::move(o));
  }
  // the input's memory, carried as the filters carry its cell array (a stage
  // that keeps the memory writes its own over it)
  out.SweepMemory.clear();
  if (input.SweepMemory.size() == input.Tets.size())
  {
    for (Index c : from)
    {
      out.SweepMemory.push_back(input.SweepMemory[c]);
    }
  }
  return slots;
}

void WriteSweepMemory(const std::vector<std::uint64_t>& memory, const std::vector<Index>& slots, ArrayMesh& out)
{
  out.SweepMemory.assign(slots.size(), 0);
  for (std::size_t c = 0; c < slots.size(); ++c)
  {
    out.SweepMemory[c] = static_cast<std::size_t>(slots[c]) < memory.size() ? memory[slots[c]] : 0;
  }
}

ArrayMesh WriteEdited(const ArrayMesh& input, const TrackedMesh& in, NodeCounts& nodes, std::vector<Index>* coreNodes,
  const std::vector<std::uint64_t>* memory)
{
  const TetMesh& mesh = in.Mesh;
  const std::vector<PointEvent>& events = in.Events;
  const std::vector<std::uint8_t>& repair = in.Kind;
  const Index inputPoints = static_cast<Index>(input.Points.size());
  std::vector<char> gone(mesh.NumberOfPoints(), 0), moved(mesh.NumberOfPoints(), 0);
  for (Index v : in.Deleted)
  {
    gone[v] = 1;
  }
  for (const PointEvent& e : events)
  {
    moved[e.Node] = 1;
  }
  ArrayMesh out;
  std::vector<Index> pointMap(mesh.NumberOfPoints(), kNoIndex), kept;
  std::vector<double> nodeOrigin, originalId;
  nodes = NodeCounts();
  for (Index v = 0; v < mesh.NumberOfPoints(); ++v)
  {
    const bool created = v >= inputPoints;
    if (gone[v] || (created && mesh.IncidentTet(v) == kNoIndex))
    {
      continue;
    }
    pointMap[v] = static_cast<Index>(kept.size());
    kept.push_back(v);
    out.Points.push_back(created || moved[v] ? mesh.Point(v) : input.Points[v]);
    if (!created && moved[v])
    {
      nodes.LargestDisplacement = std::max(nodes.LargestDisplacement, Norm(input.Points[v] - mesh.Point(v)));
    }
    nodes.Created += created;
    nodes.Moved += !created && moved[v];
    nodeOrigin.push_back(created ? 1 : moved[v] ? 2 : 0);
    originalId.push_back(created ? -1 : v);
  }
  nodes.Deleted = inputPoints - (static_cast<std::int64_t>(kept.size()) - nodes.Created);

  for (const DataArray& a : ReplayPointData(input.PointData, mesh.NumberOfPoints(), events))
  {
    DataArray o{ a.Name, a.Components, a.Integral, {} };
    o.Values.reserve(kept.size() * a.Components);
    for (Index v : kept)
    {
      o.Values.insert(o.Values.end(), a.Values.begin() + std::size_t(v) * a.Components,
        a.Values.begin() + std::size_t(v + 1) * a.Components);
    }
    out.SetPointArray(std::move(o));
  }
  out.SetPointArray(Integral("NodeOrigin", std::move(nodeOrigin)));
  out.SetPointArray(Integral("OriginalPointId", std::move(originalId)));

  const std::vector<Index> slots = WriteTets(input, in, &pointMap, out);
  std::vector<double> repairType(slots.size(), 0.0);
  for (std::size_t c = 0; c < slots.size(); ++c)
  {
    repairType[c] = slots[c] < static_cast<Index>(repair.size()) ? repair[slots[c]] : 0;
  }
  out.SetCellArray(Integral("RepairType", std::move(repairType)));
  if (memory)
  {
    WriteSweepMemory(*memory, slots, out);
  }
  if (coreNodes)
  {
    *coreNodes = std::move(kept);
  }
  return out;
}

ArrayMesh WriteUnchanged(const ArrayMesh& input)
{
  ArrayMesh out = input;
  out.Report.clear();
  std::vector<double> ids(input.Points.size());
  std::iota(ids.begin(), ids.end(), 0.0);
  out.SetPointArray(Integral("NodeOrigin", std::vector<double>(input.Points.size(), 0.0)));
  out.SetPointArray(Integral("OriginalPointId", std::move(ids)));
  out.SetCellArray(Integral("RepairType", std::vector<double>(input.Tets.size(), 0.0)));
  return out;
}
} // namespace api
} // namespace localremesh
