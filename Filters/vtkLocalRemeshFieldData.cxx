#include "vtkLocalRemeshFieldData.h"

#include "vtkAlgorithm.h"
#include "vtkDoubleArray.h"
#include "vtkFieldData.h"
#include "vtkIdTypeArray.h"
#include "vtkMultiProcessController.h"
#include "vtkSmartPointer.h"


#include <algorithm>
#include <cassert>
#include <sstream>
#include <string>

namespace
{
using localremesh::api::Merge;

/// What one component of an array means across pieces (StageRecords' table;
/// an array no stage writes: by component).
Merge MergeOf(const std::string& array, const char* component)
{
  const localremesh::api::RecordInfo* record = localremesh::api::FindStageRecord(array);
  const Merge merge = record ? record->AcrossPieces : Merge::ByComponent;
  if (merge != Merge::ByComponent)
  {
    return merge;
  }
  const std::string c = component ? component : "";
  return c == "Minimum" ? Merge::Minimum : c == "Maximum" ? Merge::Maximum : c == "Mean" ? Merge::Mean : Merge::Sum;
}

/// One array from the same-named arrays of the pieces that have it.
vtkSmartPointer<vtkAbstractArray> ReduceArray(
  const std::vector<vtkDataArray*>& arrays, const std::vector<double>& cells)
{
  vtkDataArray* first = arrays.front();
  vtkSmartPointer<vtkDataArray> whole = vtk::TakeSmartPointer(first->NewInstance());
  whole->SetName(first->GetName());
  const int components = first->GetNumberOfComponents();
  whole->SetNumberOfComponents(components);
  for (int k = 0; k < components; ++k)
  {
    if (const char* name = first->GetComponentName(k))
    {
      whole->SetComponentName(k, name);
    }
  }
  if (MergeOf(first->GetName(), first->GetComponentName(0)) == Merge::Concatenate)
  {
    for (vtkDataArray* a : arrays)
    {
      whole->InsertTuples(whole->GetNumberOfTuples(), a->GetNumberOfTuples(), 0, a);
    }
    return whole;
  }
  whole->SetNumberOfTuples(first->GetNumberOfTuples());
  int countComponent = -1;
  for (int k = 0; k < components; ++k)
  {
    if (first->GetComponentName(k) && std::string(first->GetComponentName(k)) == "Count")
    {
      countComponent = k;
    }
  }
  for (vtkIdType t = 0; t < first->GetNumberOfTuples(); ++t)
  {
    for (int k = 0; k < components; ++k)
    {
      const Merge rule = MergeOf(first->GetName(), first->GetComponentName(k));
      double value = first->GetComponent(t, k), weight = 0.0, sum = 0.0;
      for (std::size_t p = 0; p < arrays.size(); ++p)
      {
        vtkDataArray* a = arrays[p];
        if (t >= a->GetNumberOfTuples() || a->GetNumberOfComponents() != components)
        {
          continue;
        }
        const double x = a->GetComponent(t, k);
        const double w = countComponent >= 0 ? a->GetComponent(t, countComponent) : cells[p];
        sum += rule == Merge::Mean ? w * x : x;
        weight += w;
        value = rule == Merge::Minimum ? std::min(value, x) : rule == Merge::Maximum ? std::max(value, x) : value;
      }
      if (rule == Merge::Sum)
      {
        value = sum;
      }
      else if (rule == Merge::Mean)
      {
        value = weight > 0 ? sum / weight : 0.0;
      }
      whole->SetComponent(t, k, value);
    }
  }
  return whole;
}

/// The arrays computed from others, once those are final.
void Derive(vtkFieldData* fd)
{
  vtkDataArray* before = fd->GetArray("TetsBelowThresholdBefore");
  vtkDataArray* after = fd->GetArray("TetsBelowThresholdAfter");
  vtkDataArray* removed = fd->GetArray("PercentRemovedBelowThreshold");
  for (vtkIdType i = 0; before && after && removed && i < removed->GetNumberOfTuples(); ++i)
  {
    const double b = before->GetTuple1(i);
    removed->SetTuple1(i, b > 0 ? 100.0 * (b - after->GetTuple1(i)) / b : 0.0);
  }
}

/// `whole`'s `after` plus what the layer's run changed of it (after - before).
void AddChange(vtkFieldData* whole, vtkFieldData* layer, const char* after, const char* before,
  int afterComponent = -1, int beforeComponent = -1)
{
  vtkDataArray* w = whole->GetArray(after);
  vtkDataArray* a = layer->GetArray(after);
  vtkDataArray* b = layer->GetArray(before);
  if (!w || !a || !b || w->GetNumberOfTuples() != a->GetNumberOfTuples() || a->GetNumberOfTuples() != b->GetNumberOfTuples())
  {
    return;
  }
  for (vtkIdType t = 0; t < w->GetNumberOfTuples(); ++t)
  {
    for (int k = 0; k < w->GetNumberOfComponents(); ++k)
    {
      if (afterComponent < 0 || k == afterComponent)
      {
        const int ka = afterComponent < 0 ? k : afterComponent, kb = beforeComponent < 0 ? k : beforeComponent;
        w->SetComponent(t, k, w->GetComponent(t, k) + a->GetComponent(t, ka) - b->GetComponent(t, kb));
      }
    }
  }
}
}

namespace vtkLocalRemeshFieldData
{
bool IsStageRecord(const std::string& name)
{
  return localremesh::api::IsStageRecord(name);
}

void AddSummary(vtkFieldData* fd, const localremesh::api::Summary& summary)
{
  for (const localremesh::api::SummaryEntry& e : summary)
  {
    assert(IsStageRecord(e.Name));
    vtkSmartPointer<vtkDataArray> array;
    if (e.Integral)
    {
      array = vtkSmartPointer<vtkIdTypeArray>::New();
    }
    else
    {
      array = vtkSmartPointer<vtkDoubleArray>::New();
    }
    array->SetName(e.Name.c_str());
    if (e.Components.empty())
    {
      array->SetNumberOfTuples(static_cast<vtkIdType>(e.Values.size()));
      for (std::size_t i = 0; i < e.Values.size(); ++i)
      {
        array->SetTuple1(static_cast<vtkIdType>(i), e.Values[i]);
      }
    }
    else
    {
      array->SetNumberOfComponents(static_cast<int>(e.Components.size()));
      for (std::size_t k = 0; k < e.Components.size(); ++k)
      {
        array->SetComponentName(static_cast<vtkIdType>(k), e.Components[k].c_str());
      }
      array->InsertNextTuple(e.Values.data());
    }
    fd->AddArray(array);
  }
}

void CarryUpstream(vtkFieldData* input, vtkFieldData* output)
{
  if (input == output)
  {
    return;
  }
  output->Initialize();
  for (int a = 0; input && a < input->GetNumberOfArrays(); ++a)
  {
    vtkAbstractArray* array = input->GetAbstractArray(a);
    if (!array->GetName() || !IsStageRecord(array->GetName()))
    {
      output->AddArray(array);
    }
  }
}

void AddMotion(vtkFieldData* fd, const localremesh::MeshMotionReport& motion, double seconds)
{
  localremesh::api::Summary s;
  localremesh::api::AddMotion(s, motion, seconds);
  AddSummary(fd, s);
}

void AddTuple(vtkFieldData* fd, const char* name, std::initializer_list<const char*> components,
  const std::vector<double>& values)
{
  localremesh::api::Summary s;
  localremesh::api::AddTuple(s, name, components, values);
  AddSummary(fd, s);
}

void Reduce(const std::vector<vtkFieldData*>& pieces, const std::vector<double>& cells, vtkFieldData* whole)
{
  for (vtkFieldData* piece : pieces)
  {
    for (int a = 0; a < piece->GetNumberOfArrays(); ++a)
    {
      const char* name = piece->GetAbstractArray(a)->GetName();
      if (!name || whole->HasArray(name))
      {
        continue;
      }
      std::vector<vtkDataArray*> arrays;
      std::vector<double> weights;
      for (std::size_t p = 0; p < pieces.size(); ++p)
      {
        if (vtkDataArray* same = pieces[p]->GetArray(name))
        {
          arrays.push_back(same);
          weights.push_back(cells[p]);
        }
      }
      if (arrays.empty())
      {
        whole->AddArray(piece->GetAbstractArray(a)); // not numbers: the first piece's
      }
      else
      {
        whole->AddArray(ReduceArray(arrays, weights));
      }
    }
  }
  Derive(whole);
}

void AddSeamLayer(vtkFieldData* whole, vtkFieldData* layer)
{
  // What the layer's run found there was what the first phase left there.
  AddChange(whole, layer, "DegenerateLeft", "DegenerateFound");
  AddChange(whole, layer, "DegenerateTypeCountsAfter", "DegenerateTypeCountsBefore");
  AddChange(whole, layer, "TetsBelowThresholdAfter", "TetsBelowThresholdBefore");
  AddChange(whole, layer, "InvertedTets", "InvertedTets", 1, 0);
  for (int a = 0; a < layer->GetNumberOfArrays(); ++a)
  {
    vtkAbstractArray* array = layer->GetAbstractArray(a);
    vtkSmartPointer<vtkAbstractArray> copy = vtk::TakeSmartPointer(array->NewInstance());
    copy->DeepCopy(array);
    copy->SetName((std::string("Seam") + array->GetName()).c_str());
    whole->AddArray(copy);
  }
  Derive(whole);
}

void WarnWhatIsLeft(vtkAlgorithm* filter, vtkFieldData* fd, vtkMultiProcessController* controller)
{
  const std::string left = LeftWarning(fd);
  if (!left.empty() && (!controller || controller->GetLocalProcessId() == 0))
  {
    vtkWarningWithObjectMacro(filter, << left);
  }
}

std::string LeftWarning(vtkFieldData* fd)
{
  std::ostringstream text;
  vtkDataArray* left = fd->GetArray("DegenerateLeft");
  const double total = left && left->GetNumberOfTuples() == 4
    ? left->GetTuple1(0) + left->GetTuple1(1) + left->GetTuple1(2) + left->GetTuple1(3)
    : 0.0;
  if (total > 0)
  {
    text << total << " degenerate tet(s) left (Type I-IV: " << left->GetTuple1(0) << ", " << left->GetTuple1(1)
         << ", " << left->GetTuple1(2) << ", " << left->GetTuple1(3)
         << "); why the last repair failed for each type is in the field data arrays Left*";
  }
  // Reconnect and Remove count them in InvertedTets, Local Remesh by type
  vtkDataArray* inverted = fd->GetArray("InvertedTets");
  vtkDataArray* types = fd->GetArray("DegenerateTypeCountsAfter");
  const double invalid = inverted && inverted->GetNumberOfComponents() == 2 ? inverted->GetComponent(0, 1)
    : types && types->GetNumberOfComponents() == localremesh::kNumberOfDegenerateTypes
    ? types->GetComponent(0, localremesh::Inverted - localremesh::NotATet)
    : 0.0;
  if (invalid > 0)
  {
    text << (total > 0 ? "; " : "") << invalid
         << " tet(s) left inverted or flat (not positive by the exact orientation test), which no change here could untangle";
    vtkDataArray* why = fd->GetArray("InvertedLeft");
    if (why && why->GetNumberOfComponents() == 2)
    {
      text << " (every node locked: " << why->GetComponent(0, 0)
           << "; no flip or move of their free nodes found: " << why->GetComponent(0, 1) << ")";
    }
  }
  return text.str();
}
}
