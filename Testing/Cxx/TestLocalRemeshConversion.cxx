// VTK grid -> core mesh: tets only, region values, non-tet faces, and the locks
// that follow from them; bad input named in VTK's own cell numbering.
#include "vtkLocalRemeshConversion.h"

#include "vtkCellData.h"
#include "vtkDataSetAttributes.h"
#include "vtkIntArray.h"
#include "vtkNew.h"
#include "vtkPoints.h"
#include "vtkUnsignedCharArray.h"
#include "vtkUnstructuredGrid.h"

#include <gtest/gtest.h>

using namespace localremesh;

namespace
{
// Tets A = (0,1,2,3) and B = (1,2,4,3) share face (1,2,3); a wedge sits on A's
// face (0,1,2); a triangle cell lies on B's face (2,3,4). Cell 0 is a vertex.
vtkNew<vtkUnstructuredGrid> MixedGrid()
{
  vtkNew<vtkPoints> points;
  for (auto p : { std::array<double, 3>{ 0, 0, 0 }, { 1, 0, 0 }, { 0, 1, 0 }, { 0, 0, 1 },
         { 1, 1, 1 }, { 0, 0, -1 }, { 1, 0, -1 }, { 0, 1, -1 } })
  {
    points->InsertNextPoint(p.data());
  }
  vtkNew<vtkUnstructuredGrid> grid;
  grid->SetPoints(points);
  const vtkIdType vertex[1] = { 7 }, a[4] = { 0, 1, 2, 3 }, b[4] = { 1, 2, 4, 3 },
                  wedge[6] = { 0, 1, 2, 5, 6, 7 }, triangle[3] = { 2, 3, 4 };
  grid->InsertNextCell(VTK_VERTEX, 1, vertex);
  grid->InsertNextCell(VTK_TETRA, 4, a);
  grid->InsertNextCell(VTK_WEDGE, 6, wedge);
  grid->InsertNextCell(VTK_TETRA, 4, b);
  grid->InsertNextCell(VTK_TRIANGLE, 3, triangle);
  vtkNew<vtkIntArray> material;
  material->SetName("Material");
  for (int value : { 0, 1, 0, 2, 0 })
  {
    material->InsertNextValue(value);
  }
  grid->GetCellData()->AddArray(material);
  return grid;
}
}

TEST(vtkLocalRemeshConversion, TetsRegionsAndLocks)
{
  auto grid = MixedGrid();
  vtkLocalRemeshConversion::TetMeshInput in;
  std::string error;
  ASSERT_TRUE(vtkLocalRemeshConversion::ToTetMesh(grid, "Material", in, error)) << error;
  EXPECT_EQ(in.Mesh.NumberOfTets(), 2);
  EXPECT_EQ(in.CellOfTet, (std::vector<localremesh::Index>{ 1, 3 }));
  EXPECT_EQ(in.Regions, (std::vector<std::int64_t>{ 1, 2 }));
  EXPECT_EQ(in.NonTetFaces.size(), 3u); // the wedge's two caps and the triangle
  const MeshLocks locks = ComputeLocks(in.Mesh, in.Regions, in.NonTetFaces);
  EXPECT_EQ(locks.NumberOfLockedFaces[int(FaceKind::Boundary)], 4);
  EXPECT_EQ(locks.NumberOfLockedFaces[int(FaceKind::NonTetInterface)], 2);
  EXPECT_EQ(locks.NumberOfLockedFaces[int(FaceKind::RegionInterface)], 1);

  // no region array: the shared face is free
  ASSERT_TRUE(vtkLocalRemeshConversion::ToTetMesh(grid, nullptr, in, error));
  EXPECT_TRUE(in.Regions.empty());
  EXPECT_EQ(ComputeLocks(in.Mesh, in.Regions, in.NonTetFaces)
              .NumberOfLockedFaces[int(FaceKind::RegionInterface)],
    0);
}

TEST(vtkLocalRemeshConversion, GhostTetsLockTheirFaces)
{
  auto grid = MixedGrid();
  // tet B belongs to another piece
  vtkNew<vtkUnsignedCharArray> ghosts;
  ghosts->SetName(vtkDataSetAttributes::GhostArrayName());
  for (int value : { 0, 0, 0, static_cast<int>(vtkDataSetAttributes::DUPLICATECELL), 0 })
  {
    ghosts->InsertNextValue(value);
  }
  grid->GetCellData()->AddArray(ghosts);
  vtkLocalRemeshConversion::TetMeshInput in;
  std::string error;
  ASSERT_TRUE(vtkLocalRemeshConversion::ToTetMesh(grid, nullptr, in, error)) << error;
  EXPECT_EQ(in.Mesh.NumberOfTets(), 1);
  EXPECT_EQ(in.CellOfTet, (std::vector<localremesh::Index>{ 1 }));
  const MeshLocks locks = ComputeLocks(in.Mesh, in.Regions, in.NonTetFaces);
  // tet A's face against the ghost tet is locked like the one against the wedge
  EXPECT_EQ(locks.NumberOfLockedFaces[int(FaceKind::NonTetInterface)], 2);
}

TEST(vtkLocalRemeshConversion, BadInputIsNamed)
{
  auto grid = MixedGrid();
  vtkLocalRemeshConversion::TetMeshInput in;
  std::string error;
  EXPECT_FALSE(vtkLocalRemeshConversion::ToTetMesh(grid, "NoSuchArray", in, error));
  EXPECT_NE(error.find("'NoSuchArray'"), std::string::npos) << error;

  const vtkIdType again[4] = { 3, 2, 1, 0 }; // cell 5: tet A once more
  grid->InsertNextCell(VTK_TETRA, 4, again);
  vtkIntArray::SafeDownCast(grid->GetCellData()->GetArray("Material"))->InsertNextValue(1);
  EXPECT_FALSE(vtkLocalRemeshConversion::ToTetMesh(grid, "Material", in, error));
  // A duplicate of a tet with a neighbour puts three tets on their shared face
  EXPECT_NE(error.find("of cell 1 is shared by 3 tets"), std::string::npos) << error;
}
