// The bad-input catalogue (docs/user-guide.md, "Bad input"): every input of
// its table on every filter, with the outcome the table gives: an error (a
// ParaView error, never a crash), a warning, or a valid result (no error; the
// shared invariant checker holds between a mesh input and the output). The
// table is read from the guide, so the guide and this test cannot drift: a row
// without its case here, or a case without its row, fails.
#include "vtkCheckMeshInvariants.h"
#include "vtkComputeEENEQuality.h"
#include "vtkLocalRemesh.h"
#include "vtkPseudoElasticDeform.h"
#include "vtkReconnectDPFlips.h"
#include "vtkRemoveDegenerateTets.h"

#include "TestHelpers.h"

#include "vtkCellData.h"
#include "vtkDoubleArray.h"
#include "vtkFloatArray.h"
#include "vtkIntArray.h"
#include "vtkLogger.h"
#include "vtkPointData.h"
#include "vtkStringOutputWindow.h"
#include "vtkUnsignedCharArray.h"

#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <functional>
#include <limits>
#include <map>
#include <sstream>

namespace
{
/// What a case gives the filters: the grid and the properties it sets.
struct Input
{
  vtkSmartPointer<vtkUnstructuredGrid> Grid = vtkSmartPointer<vtkUnstructuredGrid>::New();
  std::string RegionArray;                          ///< for the stages that have one
  std::string DisplacementArray = "Displacement";   ///< Pseudo-Elastic Deform's and Local Remesh's
  std::string SizeArray;                            ///< Local Remesh's
  double SplitAbove = 0.0, CollapseBelow = 0.0;     ///< Local Remesh's band (0: default)
  bool Mesh = true; ///< a conforming mesh: a valid result keeps every invariant
};

/// A double array of `components` per tuple, every value `value`, added to `data`.
vtkDataArray* AddArray(vtkDataSetAttributes* data, const char* name, int components, vtkIdType tuples, double value)
{
  vtkNew<vtkDoubleArray> array;
  array->SetName(name);
  array->SetNumberOfComponents(components);
  array->SetNumberOfTuples(tuples);
  array->Fill(value);
  data->AddArray(array);
  return array;
}

/// JitteredBlock(2) (48 tets, double coordinates) with a zero displacement
/// and a region array.
Input Block()
{
  Input in;
  in.Grid->DeepCopy(JitteredBlock(2));
  vtkNew<vtkPoints> points;
  points->SetDataTypeToDouble();
  points->DeepCopy(in.Grid->GetPoints());
  in.Grid->SetPoints(points);
  AddArray(in.Grid->GetPointData(), "Displacement", 3, in.Grid->GetNumberOfPoints(), 0.0);
  vtkNew<vtkIntArray> region;
  region->SetName("Region");
  for (vtkIdType c = 0; c < in.Grid->GetNumberOfCells(); ++c)
  {
    region->InsertNextValue(c < 24 ? 1 : 2);
  }
  in.Grid->GetCellData()->AddArray(region);
  return in;
}

/// The block with every coordinate times `scale`.
Input Scaled(double scale)
{
  Input in = Block();
  for (vtkIdType v = 0; v < in.Grid->GetNumberOfPoints(); ++v)
  {
    double x[3];
    in.Grid->GetPoint(v, x);
    in.Grid->GetPoints()->SetPoint(v, scale * x[0], scale * x[1], scale * x[2]);
  }
  return in;
}

void AddCell(vtkUnstructuredGrid* grid, int type, std::initializer_list<vtkIdType> ids)
{
  grid->InsertNextCell(type, vtkIdType(ids.size()), ids.begin());
  for (int a = 0; a < grid->GetCellData()->GetNumberOfArrays(); ++a)
  {
    vtkDataArray* array = grid->GetCellData()->GetArray(a);
    array->InsertNextTuple(array->GetTuple(0));
  }
}

/// The cell's points as a new cell of the given type (a duplicate, a variant).
std::vector<vtkIdType> CellPoints(vtkUnstructuredGrid* grid, vtkIdType cell)
{
  vtkNew<vtkIdList> ids;
  grid->GetCellPoints(cell, ids);
  return std::vector<vtkIdType>(ids->begin(), ids->end());
}

const std::map<std::string, std::function<Input()>>& Cases()
{
  static const std::map<std::string, std::function<Input()>> cases = {
    { "an empty grid",
      [] {
        Input in;
        in.Grid->SetPoints(vtkNew<vtkPoints>());
        return in;
      } },
    { "points and no cells",
      [] {
        Input in = Block();
        in.Grid->SetCells(VTK_TETRA, vtkNew<vtkCellArray>());
        in.Grid->GetCellData()->Initialize();
        return in;
      } },
    { "a good mesh", [] { return Block(); } },
    { "float coordinates",
      [] {
        Input in = Block();
        vtkNew<vtkPoints> points;
        points->SetDataTypeToFloat();
        points->DeepCopy(in.Grid->GetPoints());
        in.Grid->SetPoints(points);
        return in;
      } },
    { "a NaN coordinate",
      [] {
        Input in = Block();
        in.Grid->GetPoints()->SetPoint(13, std::nan(""), 1.0, 0.3);
        in.Mesh = false;
        return in;
      } },
    { "an infinite coordinate",
      [] {
        Input in = Block();
        in.Grid->GetPoints()->SetPoint(0, std::numeric_limits<double>::infinity(), 0.0, 0.0);
        in.Mesh = false;
        return in;
      } },
    { "coordinates near 1e25", [] { return Scaled(1e25); } },
    { "coordinates near 1e-25", [] { return Scaled(1e-25); } },
    { "coordinates near 1e200", [] { return Scaled(1e200); } },
    { "coordinates near 1e-200", [] { return Scaled(1e-200); } },
    { "a point id out of range",
      [] {
        Input in = Block();
        AddCell(in.Grid, VTK_TETRA, { 0, 1, 3, in.Grid->GetNumberOfPoints() + 5 });
        in.Mesh = false;
        return in;
      } },
    { "non-tet cells only",
      [] {
        Input in;
        vtkNew<vtkPoints> points;
        for (int k = 0; k < 8; ++k)
        {
          points->InsertNextPoint(k & 1, (k >> 1) & 1, (k >> 2) & 1);
        }
        in.Grid->SetPoints(points);
        const vtkIdType hex[8] = { 0, 1, 3, 2, 4, 5, 7, 6 };
        in.Grid->InsertNextCell(VTK_HEXAHEDRON, 8, hex);
        AddArray(in.Grid->GetPointData(), "Displacement", 3, 8, 0.0);
        return in;
      } },
    { "tets with triangles and quadratic tets",
      [] {
        Input in = Block();
        const auto tet = CellPoints(in.Grid, 0);
        AddCell(in.Grid, VTK_TRIANGLE, { tet[0], tet[1], tet[2] });
        AddCell(in.Grid, VTK_QUADRATIC_TETRA, { 0, 1, 3, 9, 0, 1, 3, 9, 0, 1 });
        in.Mesh = false; // (the checker compares tets; the quadratic cell is nonsense geometry)
        return in;
      } },
    { "a face shared by three tets",
      [] {
        Input in = Block();
        const auto tet = CellPoints(in.Grid, 0);
        const vtkIdType apex = in.Grid->GetPoints()->InsertNextPoint(-0.5, -0.5, -0.5);
        in.Grid->GetPointData()->GetArray("Displacement")->InsertNextTuple3(0, 0, 0);
        AddCell(in.Grid, VTK_TETRA, { tet[0], tet[1], tet[2], apex });
        AddCell(in.Grid, VTK_TETRA, { tet[0], tet[2], tet[1], apex });
        in.Mesh = false;
        return in;
      } },
    { "a tet with a repeated node",
      [] {
        Input in = Block();
        const auto tet = CellPoints(in.Grid, 0);
        AddCell(in.Grid, VTK_TETRA, { tet[0], tet[1], tet[2], tet[0] });
        in.Mesh = false;
        return in;
      } },
    { "the same tet twice",
      [] {
        Input in = Block();
        const auto tet = CellPoints(in.Grid, 20);
        AddCell(in.Grid, VTK_TETRA, { tet[0], tet[1], tet[2], tet[3] });
        in.Mesh = false;
        return in;
      } },
    { "inverted tets",
      [] {
        Input in = Block();
        // the one interior node of the block pushed through a face of its star
        double x[3];
        in.Grid->GetPoint(13, x);
        in.Grid->GetPoints()->SetPoint(13, x[0] + 0.9, x[1] + 0.9, x[2] + 0.3);
        return in;
      } },
    { "flat tets",
      [] {
        Input in = Block();
        for (vtkIdType v = 0; v < in.Grid->GetNumberOfPoints(); ++v)
        {
          double x[3];
          in.Grid->GetPoint(v, x);
          in.Grid->GetPoints()->SetPoint(v, x[0], x[1], 0.0);
        }
        in.Mesh = false; // every tet flat: no volume to keep
        return in;
      } },
    { "points no cell uses",
      [] {
        Input in = Block();
        in.Grid->GetPoints()->InsertNextPoint(7.0, 7.0, 7.0);
        in.Grid->GetPointData()->GetArray("Displacement")->InsertNextTuple3(0, 0, 0);
        return in;
      } },
    { "ghost cells",
      [] {
        Input in = Block();
        vtkNew<vtkUnsignedCharArray> ghosts;
        ghosts->SetName(vtkDataSetAttributes::GhostArrayName());
        for (vtkIdType c = 0; c < in.Grid->GetNumberOfCells(); ++c)
        {
          ghosts->InsertNextValue(c >= 40 ? vtkDataSetAttributes::DUPLICATECELL : 0);
        }
        in.Grid->GetCellData()->AddArray(ghosts);
        in.Mesh = false; // (the ghosts' faces are locked; the checker knows nothing of ghosts)
        return in;
      } },
    { "RegionArray not in the input",
      [] {
        Input in = Block();
        in.RegionArray = "Nope";
        return in;
      } },
    { "RegionArray a point array",
      [] {
        Input in = Block();
        AddArray(in.Grid->GetPointData(), "PointRegion", 1, in.Grid->GetNumberOfPoints(), 1.0);
        in.RegionArray = "PointRegion";
        return in;
      } },
    { "RegionArray with 3 components",
      [] {
        Input in = Block();
        AddArray(in.Grid->GetCellData(), "CellVectors", 3, in.Grid->GetNumberOfCells(), 1.0);
        in.RegionArray = "CellVectors";
        return in;
      } },
    { "DisplacementArray not in the input",
      [] {
        Input in = Block();
        in.DisplacementArray = "Nope";
        return in;
      } },
    { "DisplacementArray NaN at a boundary node",
      [] {
        Input in = Block();
        in.Grid->GetPointData()->GetArray("Displacement")->SetTuple3(0, std::nan(""), 0, 0);
        return in;
      } },
    { "SizeArray not positive",
      [] {
        Input in = Block();
        AddArray(in.Grid->GetPointData(), "Size", 1, in.Grid->GetNumberOfPoints(), 1.0)->SetTuple1(5, -1.0);
        in.SizeArray = "Size";
        return in;
      } },
    { "SplitAbove below twice CollapseBelow",
      [] {
        Input in = Block();
        in.SplitAbove = 1.5;
        in.CollapseBelow = 0.9;
        return in;
      } },
  };
  return cases;
}

/// What a filter did with an input.
struct Outcome
{
  std::string Errors, Warnings;
  vtkSmartPointer<vtkUnstructuredGrid> Output;
};

template <typename F>
Outcome Run(F* filter, const Input& in, const std::function<void()>& set = {})
{
  Outcome out;
  filter->SetInputData(0, in.Grid);
  RecordErrors(filter, out.Errors);
  RecordWarnings(filter, out.Warnings);
  if (set)
  {
    set();
  }
  filter->Update();
  out.Output = filter->GetOutput();
  return out;
}

/// Local Remesh with the input's arrays and band, and with `moving` its motion inside.
Outcome RunLocalRemesh(const Input& in, bool moving)
{
  vtkNew<vtkLocalRemesh> f;
  return Run(f.Get(), in, [&] {
    f->SetRegionArray(in.RegionArray.c_str());
    f->SetSizeArray(in.SizeArray.c_str());
    if (moving)
    {
      f->SetDisplacementArray(in.DisplacementArray.c_str());
    }
    if (in.SplitAbove > 0)
    {
      f->SetSplitAbove(in.SplitAbove);
      f->SetCollapseBelow(in.CollapseBelow);
    }
  });
}

const std::map<std::string, std::function<Outcome(const Input&)>>& Filters()
{
  static const std::map<std::string, std::function<Outcome(const Input&)>> filters = {
    { "Compute EE/NE Quality",
      [](const Input& in) {
        vtkNew<vtkComputeEENEQuality> f;
        return Run(f.Get(), in);
      } },
    { "Reconnect (DP Flips)",
      [](const Input& in) {
        vtkNew<vtkReconnectDPFlips> f;
        return Run(f.Get(), in, [&] { f->SetRegionArray(in.RegionArray.c_str()); });
      } },
    { "Remove Degenerate Tets",
      [](const Input& in) {
        vtkNew<vtkRemoveDegenerateTets> f;
        return Run(f.Get(), in, [&] { f->SetRegionArray(in.RegionArray.c_str()); });
      } },
    { "Pseudo-Elastic Deform",
      [](const Input& in) {
        vtkNew<vtkPseudoElasticDeform> f;
        return Run(f.Get(), in, [&] {
          f->SetRegionArray(in.RegionArray.c_str());
          f->SetInputArrayToProcess(
            0, 0, 0, vtkDataObject::FIELD_ASSOCIATION_POINTS, in.DisplacementArray.c_str());
        });
      } },
    { "Local Remesh", [](const Input& in) { return RunLocalRemesh(in, false); } },
    { "Local Remesh with DisplacementArray", [](const Input& in) { return RunLocalRemesh(in, true); } },
    { "Check Mesh Invariants",
      [](const Input& in) {
        vtkNew<vtkCheckMeshInvariants> f;
        return Run(f.Get(), in, [&] {
          f->SetInputData(1, in.Grid);
          f->SetRegionArray(in.RegionArray.c_str());
        });
      } },
  };
  return filters;
}

/// A VTK message without its "ERROR: In file, line" header and object address.
std::string Message(const std::string& text)
{
  const auto start = text.find("): ");
  return start == std::string::npos ? text : text.substr(start + 3, text.find('\n', start) - start - 3);
}

std::vector<std::string> Cells(const std::string& line)
{
  std::vector<std::string> cells;
  std::stringstream row(line);
  std::string cell;
  std::getline(row, cell, '|'); // before the first bar
  while (std::getline(row, cell, '|'))
  {
    const auto first = cell.find_first_not_of(' '), last = cell.find_last_not_of(' ');
    cells.push_back(first == std::string::npos ? "" : cell.substr(first, last - first + 1));
  }
  if (!cells.empty() && cells.back().empty())
  {
    cells.pop_back();
  }
  return cells;
}

/// The catalogue: its header (filters) and rows (input, outcomes), from the guide.
std::vector<std::vector<std::string>> Catalogue()
{
  std::ifstream guide(LOCALREMESH_USER_GUIDE);
  std::vector<std::vector<std::string>> rows;
  bool inSection = false;
  for (std::string line; std::getline(guide, line);)
  {
    if (line.rfind("### ", 0) == 0)
    {
      inSection = line == "### Bad input";
      continue;
    }
    if (inSection && line.rfind("|", 0) == 0 && line.find("---") == std::string::npos)
    {
      rows.push_back(Cells(line));
    }
  }
  return rows;
}
} // namespace

TEST(BadInput, EveryCaseOfTheCatalogueOnEveryFilter)
{
  const auto rows = Catalogue();
  ASSERT_GT(rows.size(), 1u) << "no table under '### Bad input' in " << LOCALREMESH_USER_GUIDE;
  const std::vector<std::string>& header = rows.front();
  ASSERT_EQ(header.size(), Filters().size() + 1);
  for (std::size_t k = 1; k < header.size(); ++k)
  {
    ASSERT_TRUE(Filters().count(header[k])) << "the catalogue's column '" << header[k] << "' is not a filter here";
  }
  // the executives' "request failed" messages to a string, not the terminal
  vtkNew<vtkStringOutputWindow> quiet;
  vtkOutputWindow::SetInstance(quiet);
  const auto verbosity = vtkLogger::GetCurrentVerbosityCutoff();
  vtkLogger::SetStderrVerbosity(vtkLogger::VERBOSITY_OFF);
  std::map<std::string, bool> covered;
  for (std::size_t r = 1; r < rows.size(); ++r)
  {
    const std::vector<std::string>& row = rows[r];
    ASSERT_EQ(row.size(), header.size()) << row.front();
    ASSERT_TRUE(Cases().count(row.front())) << "the catalogue's input '" << row.front() << "' has no case here";
    covered[row.front()] = true;
    for (std::size_t k = 1; k < header.size(); ++k)
    {
      const Input in = Cases().at(row.front())();
      const Outcome out = Filters().at(header[k])(in);
      const std::string& expected = row[k];
      const std::string what = header[k] + " on " + row.front() + ": ";
      if (expected == "error")
      {
        EXPECT_FALSE(out.Errors.empty()) << what << "no error";
      }
      else if (expected == "warning")
      {
        EXPECT_TRUE(out.Errors.empty()) << what << Message(out.Errors);
        EXPECT_FALSE(out.Warnings.empty()) << what << "no warning";
      }
      else
      {
        ASSERT_EQ(expected, "valid") << what << "the catalogue's outcomes are error, warning and valid";
        EXPECT_TRUE(out.Errors.empty()) << what << Message(out.Errors);
        if (in.Mesh && header[k] != "Check Mesh Invariants" && out.Output->GetNumberOfCells() > 0)
        {
          EXPECT_EQ(Violations(in.Grid, out.Output), "") << what;
        }
      }
    }
  }
  vtkOutputWindow::SetInstance(nullptr);
  vtkLogger::SetStderrVerbosity(verbosity);
  for (const auto& c : Cases())
  {
    EXPECT_TRUE(covered.count(c.first)) << "the case '" << c.first << "' is not in the catalogue";
  }
}
