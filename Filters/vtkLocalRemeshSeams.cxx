#include "vtkLocalRemeshSeams.h"

#include "vtkLocalRemeshConversion.h"
#include "vtkLocalRemeshFieldData.h"

#include "vtkAppendFilter.h"
#include "vtkCellArray.h"
#include "vtkCellData.h"
#include "vtkCellType.h"
#include "vtkCommunicator.h"
#include "vtkDataArray.h"
#include "vtkDoubleArray.h"
#include "vtkExtractCells.h"
#include "vtkFieldData.h"
#include "vtkIdTypeArray.h"
#include "vtkLogger.h"
#include "vtkMultiProcessController.h"
#include "vtkNew.h"
#include "vtkPointData.h"
#include "vtkPoints.h"
#include "vtkSmartPointer.h"
#include "vtkUnsignedCharArray.h"
#include "vtkUnstructuredGrid.h"
#include "vtkXMLUnstructuredGridReader.h"
#include "vtkXMLUnstructuredGridWriter.h"

#include <algorithm>
#include <array>
#include <cstring>
#include <numeric>
#include <string>
#include <unordered_map>
#include <unordered_set>
#include <vector>

namespace
{
constexpr int kTextTag = 48117;
using Triangle = std::array<vtkIdType, 3>;

using vtkLocalRemeshConversion::IsGhostCell;

bool IsOwnTet(vtkUnstructuredGrid* grid, vtkUnsignedCharArray* ghosts, vtkIdType c)
{
  return grid->GetCellType(c) == VTK_TETRA && !IsGhostCell(ghosts, c);
}

/// The ids of the cells this piece owns.
std::vector<vtkIdType> OwnCells(vtkUnstructuredGrid* grid)
{
  vtkUnsignedCharArray* ghosts = grid->GetCellGhostArray();
  std::vector<vtkIdType> own;
  for (vtkIdType c = 0; c < grid->GetNumberOfCells(); ++c)
  {
    if (!IsGhostCell(ghosts, c))
    {
      own.push_back(c);
    }
  }
  return own;
}

/// The faces of the piece's own tets that no other of them shares (sorted ids).
std::vector<Triangle> OpenFaces(vtkUnstructuredGrid* grid)
{
  vtkUnsignedCharArray* ghosts = grid->GetCellGhostArray();
  std::vector<Triangle> faces;
  vtkNew<vtkIdList> pts;
  for (vtkIdType c = 0; c < grid->GetNumberOfCells(); ++c)
  {
    if (!IsOwnTet(grid, ghosts, c))
    {
      continue;
    }
    grid->GetCellPoints(c, pts);
    for (int skip = 0; skip < 4; ++skip)
    {
      Triangle f;
      for (int k = 0, j = 0; k < 4; ++k)
      {
        if (k != skip)
        {
          f[j++] = pts->GetId(k);
        }
      }
      std::sort(f.begin(), f.end());
      faces.push_back(f);
    }
  }
  std::sort(faces.begin(), faces.end());
  std::vector<Triangle> open;
  for (std::size_t i = 0; i < faces.size();)
  {
    std::size_t j = i + 1;
    while (j < faces.size() && faces[j] == faces[i])
    {
      ++j;
    }
    if (j == i + 1)
    {
      open.push_back(faces[i]);
    }
    i = j;
  }
  return open;
}

/// Coordinates as a key, bit for bit: the copies of a node on two pieces are
/// equal (written from one node), so a point is the same on every rank, and
/// a triangle by its corners in lexicographic order is the same face.
template <std::size_t N>
struct CoordinatesHash
{
  std::size_t operator()(const std::array<double, N>& k) const
  {
    std::size_t h = 1469598103934665603ull;
    for (double x : k)
    {
      std::uint64_t bits;
      std::memcpy(&bits, &x, sizeof bits);
      h = (h ^ bits) * 1099511628211ull;
    }
    return h;
  }
};
using PointKey = std::array<double, 3>;
using FaceKey = std::array<double, 9>;

FaceKey KeyOf(vtkPoints* points, const Triangle& f)
{
  std::array<std::array<double, 3>, 3> p;
  for (int k = 0; k < 3; ++k)
  {
    points->GetPoint(f[k], p[k].data());
  }
  std::sort(p.begin(), p.end());
  FaceKey key;
  for (int k = 0; k < 9; ++k)
  {
    key[k] = p[k / 3][k % 3];
  }
  return key;
}

/// Marks the nodes on the cut: those of open faces that another rank's piece
/// has too. Returns the number of such faces.
vtkIdType MarkCut(vtkMultiProcessController* controller, vtkUnstructuredGrid* grid, std::vector<char>& cut)
{
  const std::vector<Triangle> open = OpenFaces(grid);
  std::vector<FaceKey> keys; // (contiguous: 9 doubles each)
  keys.reserve(open.size());
  for (const Triangle& f : open)
  {
    keys.push_back(KeyOf(grid->GetPoints(), f));
  }
  const int ranks = controller->GetNumberOfProcesses(), me = controller->GetLocalProcessId();
  const vtkIdType mine = static_cast<vtkIdType>(9 * keys.size());
  std::vector<vtkIdType> lengths(ranks), offsets(ranks, 0);
  controller->AllGather(&mine, lengths.data(), 1);
  for (int r = 1; r < ranks; ++r)
  {
    offsets[r] = offsets[r - 1] + lengths[r - 1];
  }
  std::vector<FaceKey> all(static_cast<std::size_t>((offsets.back() + lengths.back()) / 9));
  controller->AllGatherV(keys.empty() ? nullptr : keys.front().data(), all.empty() ? nullptr : all.front().data(), mine,
    lengths.data(), offsets.data());
  std::unordered_set<FaceKey, CoordinatesHash<9>> others;
  for (int r = 0; r < ranks; ++r)
  {
    if (r != me)
    {
      others.insert(all.begin() + offsets[r] / 9, all.begin() + (offsets[r] + lengths[r]) / 9);
    }
  }
  cut.assign(grid->GetNumberOfPoints(), 0);
  vtkIdType faces = 0;
  for (std::size_t i = 0; i < open.size(); ++i)
  {
    if (others.count(keys[i]))
    {
      ++faces;
      for (vtkIdType v : open[i])
      {
        cut[v] = 1;
      }
    }
  }
  return faces;
}

/// The piece's own cells (ghost cells are neither) split into the layer, the
/// cells with a node within `rings` node rings of the cut, and the rest.
void SplitAtCut(vtkUnstructuredGrid* grid, std::vector<char> near, int rings, std::vector<vtkIdType>& layer,
  std::vector<vtkIdType>& rest)
{
  vtkUnsignedCharArray* ghosts = grid->GetCellGhostArray();
  const vtkIdType cells = grid->GetNumberOfCells();
  std::vector<char> inLayer(cells, 0);
  vtkNew<vtkIdList> pts;
  for (int ring = 0; ring < rings; ++ring)
  {
    std::vector<char> next = near;
    for (vtkIdType c = 0; c < cells; ++c)
    {
      if (inLayer[c] || IsGhostCell(ghosts, c))
      {
        continue;
      }
      grid->GetCellPoints(c, pts);
      if (std::any_of(pts->begin(), pts->end(), [&](vtkIdType v) { return near[v] != 0; }))
      {
        inLayer[c] = 1;
        for (vtkIdType v : *pts)
        {
          next[v] = 1;
        }
      }
    }
    near = std::move(next);
  }
  for (vtkIdType c = 0; c < cells; ++c)
  {
    if (!IsGhostCell(ghosts, c))
    {
      (inLayer[c] ? layer : rest).push_back(c);
    }
  }
}

vtkSmartPointer<vtkUnstructuredGrid> Extract(vtkUnstructuredGrid* grid, const std::vector<vtkIdType>& ids)
{
  vtkNew<vtkExtractCells> extract;
  extract->SetInputData(grid);
  extract->SetCellIds(ids.data(), static_cast<vtkIdType>(ids.size()));
  extract->Update();
  auto part = vtkSmartPointer<vtkUnstructuredGrid>::New();
  part->ShallowCopy(extract->GetOutput());
  part->GetCellData()->RemoveArray(vtkDataSetAttributes::GhostArrayName());
  part->GetPointData()->RemoveArray(vtkDataSetAttributes::GhostArrayName());
  part->GetCellData()->RemoveArray("vtkOriginalCellIds"); // (the extraction's)
  return part;
}

/// `data`'s array `a` as an array of the class of `like`.
void Convert(vtkDataSetAttributes* data, int a, vtkDataArray* like)
{
  vtkDataArray* array = data->GetArray(a);
  vtkSmartPointer<vtkDataArray> copy = vtk::TakeSmartPointer(like->NewInstance());
  copy->DeepCopy(array);
  copy->SetName(array->GetName());
  const int attribute = data->IsArrayAnAttribute(a);
  data->RemoveArray(a);
  data->AddArray(copy);
  if (attribute >= 0)
  {
    data->SetActiveAttribute(copy->GetName(), attribute);
  }
}

/// `data`'s arrays in the classes of `model`'s same-named ones, global ids
/// as vtkIdTypeArray: a reader gives an Int64 array as vtkTypeInt64Array or
/// vtkIdTypeArray, and the append below drops an array whose class differs
/// between its inputs, and global ids that are not vtkIdTypeArray.
void SameClasses(vtkDataSetAttributes* model, vtkDataSetAttributes* data)
{
  vtkNew<vtkIdTypeArray> ids;
  for (int a = 0; a < data->GetNumberOfArrays(); ++a)
  {
    vtkDataArray* array = data->GetArray(a);
    vtkDataArray* like = data->IsArrayAnAttribute(a) == vtkDataSetAttributes::GLOBALIDS ? ids.GetPointer()
      : array && array->GetName()                                                      ? model->GetArray(array->GetName())
                                                                                       : nullptr;
    if (like && !array->IsA(like->GetClassName()))
    {
      Convert(data, a, like);
      a = -1; // (the arrays' order changed)
    }
  }
}

/// One mesh from meshes that share nodes (equal coordinates, equal global
/// ids) on their common faces. Empty parts are left out (they carry no
/// arrays, and the append keeps only the arrays every input has).
vtkSmartPointer<vtkUnstructuredGrid> Merge(const std::vector<vtkUnstructuredGrid*>& parts)
{
  vtkNew<vtkAppendFilter> append;
  append->MergePointsOn();
  append->SetTolerance(0.0);
  vtkUnstructuredGrid* model = nullptr;
  for (vtkUnstructuredGrid* part : parts)
  {
    if (part->GetNumberOfCells() > 0)
    {
      model = model ? model : part;
      SameClasses(model->GetPointData(), part->GetPointData()); // (the model's own global ids too)
      SameClasses(model->GetCellData(), part->GetCellData());
      append->AddInputData(part);
    }
  }
  auto merged = vtkSmartPointer<vtkUnstructuredGrid>::New();
  if (append->GetNumberOfInputConnections(0) > 0)
  {
    append->Update();
    merged->ShallowCopy(append->GetOutput());
  }
  return merged;
}

// What each node and cell went through, as the stages record it. The layer's
// run records it afresh for the layer; the first phase's record is set aside
// under this prefix and kept wherever the second phase did nothing.
const char* const kSetAside = "PhaseOne";

void SetAside(vtkDataSetAttributes* data, const char* name)
{
  if (vtkAbstractArray* array = data->GetAbstractArray(name))
  {
    array->SetName((std::string(kSetAside) + name).c_str());
  }
}

/// `second` keeps its value where the second phase changed something (the
/// stage's own rule `keep`), otherwise it takes the first phase's.
template <typename Keep>
void Compose(vtkDataSetAttributes* data, const char* name, Keep keep)
{
  const std::string aside = std::string(kSetAside) + name;
  vtkDataArray* first = data->GetArray(aside.c_str());
  vtkDataArray* second = data->GetArray(name);
  if (first && second)
  {
    for (vtkIdType i = 0; i < second->GetNumberOfTuples(); ++i)
    {
      second->SetTuple1(i, keep(first->GetTuple1(i), second->GetTuple1(i)));
    }
    data->RemoveArray(aside.c_str());
  }
  else if (first)
  {
    first->SetName(name); // the layer's run does not record this
  }
}

void SetAsidePhaseOne(vtkUnstructuredGrid* layer)
{
  SetAside(layer->GetPointData(), "NodeOrigin");
  SetAside(layer->GetPointData(), "OriginalPointId");
  SetAside(layer->GetCellData(), "RepairType");
}

void ComposeRecords(vtkUnstructuredGrid* layer)
{
  // NodeOrigin: 0 kept, 1 created, 2 moved; a node created by the first
  // phase and moved by the second is still a created one.
  Compose(layer->GetPointData(), "NodeOrigin", [](double first, double second) {
    return second == 0 || first == 1 ? first : second;
  });
  // the layer's OriginalPointId is an id in the layer; the piece's input id is the first phase's
  Compose(layer->GetPointData(), "OriginalPointId", [](double first, double second) {
    return second < 0 ? second : first;
  });
  Compose(layer->GetCellData(), "RepairType", [](double first, double second) {
    return second == 0 ? first : second;
  });
}

/// Under MPI, ids that mean the same on every rank: when the input has point
/// global ids, a run's OriginalPointId (an id in its input) becomes the
/// input node's global id, and the nodes it created (-1) get fresh global ids
/// from `next` on (interpolated ids would repeat others, and the merges
/// below merge by global id). Null when this does not apply.
vtkDataArray* WrittenOriginalIds(vtkUnstructuredGrid* input, vtkUnstructuredGrid* output)
{
  vtkDataArray* original = output->GetPointData()->GetArray("OriginalPointId");
  const bool apply = input->GetPointData()->GetGlobalIds() && output->GetPointData()->GetGlobalIds() &&
    original && original != input->GetPointData()->GetArray("OriginalPointId");
  return apply ? original : nullptr; // (an OriginalPointId passed through is an earlier run's)
}

vtkIdType CreatedNodes(vtkUnstructuredGrid* input, vtkUnstructuredGrid* output)
{
  vtkIdType created = 0;
  if (vtkDataArray* original = WrittenOriginalIds(input, output))
  {
    for (vtkIdType i = 0; i < original->GetNumberOfTuples(); ++i)
    {
      created += original->GetTuple1(i) < 0;
    }
  }
  return created;
}

void ToGlobalIds(vtkUnstructuredGrid* input, vtkUnstructuredGrid* output, vtkIdType next)
{
  vtkDataArray* original = WrittenOriginalIds(input, output);
  if (!original)
  {
    return;
  }
  vtkDataArray* ids = input->GetPointData()->GetGlobalIds();
  vtkDataArray* global = output->GetPointData()->GetGlobalIds();
  for (vtkIdType i = 0; i < original->GetNumberOfTuples(); ++i)
  {
    const auto v = static_cast<vtkIdType>(original->GetTuple1(i));
    if (v >= 0)
    {
      original->SetTuple1(i, ids->GetTuple1(v));
    }
    else
    {
      global->SetTuple1(i, static_cast<double>(next++));
    }
  }
}

/// The first global id after every rank's (0 without global ids).
vtkIdType NextGlobalId(vtkMultiProcessController* controller, vtkUnstructuredGrid* grid)
{
  vtkIdType largest = -1, all = -1;
  if (vtkDataArray* ids = grid->GetPointData()->GetGlobalIds())
  {
    for (vtkIdType i = 0; i < ids->GetNumberOfTuples(); ++i)
    {
      largest = std::max(largest, static_cast<vtkIdType>(ids->GetTuple1(i)));
    }
  }
  controller->AllReduce(&largest, &all, 1, vtkCommunicator::MAX_OP);
  return all + 1;
}

/// The arrays of `out` that a run wrote (not those of `in` passed through).
vtkSmartPointer<vtkFieldData> WrittenArrays(vtkFieldData* in, vtkFieldData* out)
{
  auto written = vtkSmartPointer<vtkFieldData>::New();
  for (int a = 0; a < out->GetNumberOfArrays(); ++a)
  {
    vtkAbstractArray* array = out->GetAbstractArray(a);
    bool passed = false;
    for (int b = 0; in && b < in->GetNumberOfArrays() && !passed; ++b)
    {
      passed = in->GetAbstractArray(b) == array;
    }
    if (!passed)
    {
      written->AddArray(array);
    }
  }
  return written;
}

// Meshes and field data travel between ranks as XML text, inline binary:
// the marshalling of data objects drops point global ids and rounds the
// doubles of an empty grid's field data to 11 digits, and appended raw XML
// does not parse on this VTK with Debian's expat.
std::string ToText(vtkUnstructuredGrid* grid)
{
  vtkNew<vtkXMLUnstructuredGridWriter> writer;
  writer->SetInputData(grid);
  writer->SetDataModeToBinary();
  writer->WriteToOutputStringOn();
  writer->Write();
  return writer->GetOutputString();
}

vtkSmartPointer<vtkUnstructuredGrid> FromText(const std::string& text)
{
  vtkNew<vtkXMLUnstructuredGridReader> reader;
  reader->ReadFromInputStringOn();
  reader->SetInputString(text);
  reader->Update();
  vtkSmartPointer<vtkUnstructuredGrid> grid = reader->GetOutput();
  return grid;
}

std::string FieldText(vtkFieldData* fd)
{
  vtkNew<vtkUnstructuredGrid> carrier;
  carrier->SetPoints(vtkNew<vtkPoints>()); // (the reader wants a Points element)
  carrier->GetFieldData()->ShallowCopy(fd);
  return ToText(carrier);
}

void SendText(vtkMultiProcessController* controller, const std::string& text, int to)
{
  const vtkIdType length = static_cast<vtkIdType>(text.size());
  controller->Send(&length, 1, to, kTextTag);
  controller->Send(text.data(), length, to, kTextTag);
}

std::string ReceiveText(vtkMultiProcessController* controller, int from)
{
  vtkIdType length = 0;
  controller->Receive(&length, 1, from, kTextTag);
  std::string text(static_cast<std::size_t>(length), '\0');
  controller->Receive(&text[0], length, from, kTextTag);
  return text;
}

/// Every rank's written arrays reduced on rank 0 (the layer's added there),
/// then the result on every rank.
vtkSmartPointer<vtkFieldData> ReduceAcrossRanks(vtkMultiProcessController* controller, vtkFieldData* mine,
  vtkIdType cells, vtkFieldData* layer)
{
  const int ranks = controller->GetNumberOfProcesses();
  std::vector<double> weights(ranks);
  const double myCells = static_cast<double>(cells);
  controller->AllGather(&myCells, weights.data(), 1);
  std::string text;
  if (controller->GetLocalProcessId() != 0)
  {
    SendText(controller, FieldText(mine), 0);
  }
  else
  {
    std::vector<vtkSmartPointer<vtkFieldData>> received{ mine };
    for (int r = 1; r < ranks; ++r)
    {
      received.push_back(FromText(ReceiveText(controller, r))->GetFieldData());
    }
    std::vector<vtkFieldData*> pieces(received.begin(), received.end());
    vtkNew<vtkFieldData> whole;
    vtkLocalRemeshFieldData::Reduce(pieces, weights, whole);
    if (layer)
    {
      vtkLocalRemeshFieldData::AddSeamLayer(whole, layer);
    }
    text = FieldText(whole);
    for (int r = 1; r < ranks; ++r)
    {
      SendText(controller, text, r);
    }
  }
  if (controller->GetLocalProcessId() != 0)
  {
    text = ReceiveText(controller, 0);
  }
  // (rank 0 too reads it back, so that every rank has the same arrays)
  vtkSmartPointer<vtkFieldData> whole = FromText(text)->GetFieldData();
  return whole;
}
}

namespace vtkLocalRemeshSeams
{
namespace
{
// every run of a stage with the SMP backend that uses the cores
StageRun OnEveryCore(const StageRun& stage)
{
  return [&stage](vtkUnstructuredGrid* input, vtkUnstructuredGrid* output, bool seam) {
    return vtkLocalRemeshConversion::WithEveryCore([&] { return stage(input, output, seam); });
  };
}
}

bool RunOnPieces(vtkMultiProcessController* controller, int rings, vtkUnstructuredGrid* input,
  vtkUnstructuredGrid* output, const StageRun& stage)
{
  const StageRun run = OnEveryCore(stage);
  if (!controller || controller->GetNumberOfProcesses() < 2)
  {
    return run(input, output, false);
  }
  const int me = controller->GetLocalProcessId(), ranks = controller->GetNumberOfProcesses();
  // every rank must reach every collective call below, whatever happened
  auto everywhere = [controller](bool ok) {
    int mine = ok ? 1 : 0, all = 0;
    controller->AllReduce(&mine, &all, 1, vtkCommunicator::MIN_OP);
    return all == 1;
  };
  vtkNew<vtkUnstructuredGrid> piece;
  const bool mineOk = run(input, piece, false);
  if (!everywhere(mineOk))
  {
    if (mineOk)
    {
      vtkLog(ERROR, "rank " << me << ": the stage failed on another rank (its error says why); no output");
    }
    output->Initialize();
    return false;
  }
  // fresh global ids for the nodes each rank created, one range per rank
  vtkIdType next = NextGlobalId(controller, input);
  std::vector<vtkIdType> created(ranks);
  const vtkIdType mineCreated = CreatedNodes(input, piece);
  controller->AllGather(&mineCreated, created.data(), 1);
  ToGlobalIds(input, piece, next + std::accumulate(created.begin(), created.begin() + me, vtkIdType(0)));
  next += std::accumulate(created.begin(), created.end(), vtkIdType(0));
  vtkSmartPointer<vtkFieldData> written = WrittenArrays(input->GetFieldData(), piece->GetFieldData());
  // the input's field data, then the whole mesh's figures
  auto finish = [&](vtkUnstructuredGrid* result, vtkFieldData* layerArrays) {
    vtkSmartPointer<vtkFieldData> whole =
      ReduceAcrossRanks(controller, written, input->GetNumberOfCells(), layerArrays);
    output->ShallowCopy(result);
    output->GetFieldData()->ShallowCopy(input->GetFieldData());
    for (int a = 0; a < whole->GetNumberOfArrays(); ++a)
    {
      output->GetFieldData()->AddArray(whole->GetAbstractArray(a));
    }
  };
  if (rings <= 0)
  {
    finish(piece, nullptr);
    return true;
  }

  std::vector<char> cut;
  const vtkIdType cutFaces = MarkCut(controller, piece, cut);
  std::vector<vtkIdType> layerIds, restIds;
  SplitAtCut(piece, cut, rings, layerIds, restIds);
  vtkSmartPointer<vtkUnstructuredGrid> rest = Extract(piece, restIds);
  vtkSmartPointer<vtkUnstructuredGrid> mine = Extract(piece, layerIds);
  vtkSmartPointer<vtkUnstructuredGrid> result = rest;
  vtkSmartPointer<vtkFieldData> layerArrays;
  bool layerOk = true;
  if (me != 0)
  {
    SendText(controller, ToText(mine), 0);
  }
  else
  {
    std::vector<vtkSmartPointer<vtkUnstructuredGrid>> parts{ mine };
    for (int r = 1; r < ranks; ++r)
    {
      parts.push_back(FromText(ReceiveText(controller, r)));
    }
    std::vector<vtkUnstructuredGrid*> raw(parts.begin(), parts.end());
    vtkSmartPointer<vtkUnstructuredGrid> layer = Merge(raw);
    layer->GetFieldData()->ShallowCopy(piece->GetFieldData());
    SetAsidePhaseOne(layer);
    vtkNew<vtkUnstructuredGrid> repaired;
    layerOk = layer->GetNumberOfCells() == 0 || run(layer, repaired, true);
    if (layerOk && layer->GetNumberOfCells() > 0)
    {
      ToGlobalIds(layer, repaired, next);
      ComposeRecords(repaired);
      layerArrays = WrittenArrays(layer->GetFieldData(), repaired->GetFieldData());
      result = Merge({ rest, repaired });
    }
  }
  if (!everywhere(layerOk))
  {
    output->Initialize();
    return false;
  }
  // the cut's faces, counted once: each is on two pieces
  vtkIdType faces = 0;
  controller->AllReduce(&cutFaces, &faces, 1, vtkCommunicator::SUM_OP);
  const vtkIdType layerCells = static_cast<vtkIdType>(layerIds.size());
  vtkIdType gathered = 0;
  controller->AllReduce(&layerCells, &gathered, 1, vtkCommunicator::SUM_OP);
  finish(result, layerArrays);
  vtkLocalRemeshFieldData::AddTuple(output->GetFieldData(), "PieceSeams", { "Pieces", "CutFaces", "LayerCells" },
    { double(ranks), double(faces / 2), double(gathered) });
  return true;
}

bool RunOnWhole(vtkMultiProcessController* controller, vtkUnstructuredGrid* input, vtkUnstructuredGrid* output,
  const StageRun& stage)
{
  const StageRun run = OnEveryCore(stage);
  if (!controller || controller->GetNumberOfProcesses() < 2)
  {
    return run(input, output, false);
  }
  const int me = controller->GetLocalProcessId(), ranks = controller->GetNumberOfProcesses();
  const vtkIdType n = input->GetNumberOfPoints();
  // per node of this piece: where the run put it, and its MeshDisplacement
  std::vector<double> moved(6 * static_cast<std::size_t>(n));
  std::string fieldText;
  int ok = 1;
  if (me != 0)
  {
    SendText(controller, ToText(input), 0);
    controller->Receive(moved.data(), static_cast<vtkIdType>(moved.size()), 0, kTextTag);
    fieldText = ReceiveText(controller, 0);
  }
  else
  {
    std::vector<vtkSmartPointer<vtkUnstructuredGrid>> pieces{ input };
    for (int r = 1; r < ranks; ++r)
    {
      pieces.push_back(FromText(ReceiveText(controller, r)));
    }
    std::vector<vtkSmartPointer<vtkUnstructuredGrid>> own; // without the ghost cells: their owner has them
    std::vector<vtkUnstructuredGrid*> parts;
    for (const auto& piece : pieces)
    {
      own.push_back(Extract(piece, OwnCells(piece)));
      parts.push_back(own.back());
    }
    vtkSmartPointer<vtkUnstructuredGrid> whole = Merge(parts);
    vtkNew<vtkUnstructuredGrid> result;
    ok = run(whole, result, false) ? 1 : 0;
    fieldText = FieldText(WrittenArrays(whole->GetFieldData(), result->GetFieldData()));
    // each piece's nodes by their coordinates in the whole mesh (bit for bit)
    std::unordered_map<PointKey, vtkIdType, CoordinatesHash<3>> index;
    for (vtkIdType v = 0; v < whole->GetNumberOfPoints(); ++v)
    {
      PointKey k;
      whole->GetPoint(v, k.data());
      index.emplace(k, v);
    }
    for (int r = 0; r < ranks; ++r)
    {
      vtkUnstructuredGrid* piece = pieces[r];
      vtkDataArray* d = result->GetPointData()->GetArray("MeshDisplacement");
      std::vector<double> where(6 * static_cast<std::size_t>(piece->GetNumberOfPoints()), 0.0);
      for (vtkIdType v = 0; v < piece->GetNumberOfPoints(); ++v)
      {
        PointKey k;
        piece->GetPoint(v, k.data());
        const auto found = index.find(k);
        double* to = &where[6 * v]; // (a node of no cell stays, with no displacement)
        std::copy(k.begin(), k.end(), to);
        if (found != index.end() && d)
        {
          result->GetPoint(found->second, to);
          d->GetTuple(found->second, to + 3);
        }
      }
      if (r == 0)
      {
        moved = std::move(where);
      }
      else
      {
        controller->Send(where.data(), static_cast<vtkIdType>(where.size()), r, kTextTag);
        SendText(controller, fieldText, r);
      }
    }
  }
  controller->Broadcast(&ok, 1, 0);
  // the piece with its nodes where the whole run put them
  output->ShallowCopy(input);
  vtkNew<vtkPoints> points;
  points->SetDataTypeToDouble();
  points->SetNumberOfPoints(n);
  vtkNew<vtkDoubleArray> displacement;
  displacement->SetName("MeshDisplacement");
  displacement->SetNumberOfComponents(3);
  displacement->SetNumberOfTuples(n);
  for (vtkIdType v = 0; v < n; ++v)
  {
    points->SetPoint(v, &moved[6 * v]);
    displacement->SetTuple(v, &moved[6 * v + 3]);
  }
  if (ok)
  {
    output->SetPoints(points);
    output->GetPointData()->AddArray(displacement);
    vtkSmartPointer<vtkFieldData> fd = FromText(fieldText)->GetFieldData();
    for (int a = 0; a < fd->GetNumberOfArrays(); ++a)
    {
      output->GetFieldData()->AddArray(fd->GetAbstractArray(a));
    }
  }
  return ok == 1;
}
}
