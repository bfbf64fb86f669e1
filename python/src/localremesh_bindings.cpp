// localremesh._core: the stages of Api/Stages.h for Python (pybind11). The
// package localremesh (python/localremesh) wraps it; this module takes and
// gives a mesh as numpy arrays and its options as a dict of the filters'
// property names in snake_case.
//
// Each stage's options are a table of keywords here, each set on the field of
// the API's option struct that the filter sets from its property (the mapping
// of Filters/vtk*.cxx and vtkLocalRemeshOptions.h), and each default is read
// from a default-constructed struct: the core's, as the filters' constructors
// read theirs. The GIL is released while a stage runs.
#include "Api/ArrayMesh.h"
#include "Api/Stages.h"

#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <functional>
#include <string>
#include <utility>
#include <vector>

namespace py = pybind11;
namespace api = localremesh::api;

namespace
{
/// The cell array the filters write the sweep memory to (ArrayMesh::SweepMemory here).
const char* const kSweepMemory = "SweepMemory";

// ----------------------------------------------------------------------------- option values
[[noreturn]] void WrongType(const std::string& stage, const std::string& keyword, const char* what, py::handle value)
{
  throw py::type_error(stage + "(): " + keyword + " must be " + what + ", not " +
    std::string(py::str(py::type::handle_of(value).attr("__name__"))));
}

bool IsBool(py::handle v)
{
  // Python's bool, numpy's (bool_; in numpy 2 named bool)
  const std::string type = py::str(py::type::handle_of(v).attr("__name__"));
  return py::isinstance<py::bool_>(v) || type == "bool_" || type == "bool";
}

bool IsInteger(py::handle v)
{
  // int, numpy integers (anything with __index__), not bool
  return !IsBool(v) && (py::isinstance<py::int_>(v) || py::hasattr(v, "__index__")) && !py::isinstance<py::float_>(v);
}

bool ToBool(const std::string& stage, const std::string& keyword, py::handle v)
{
  if (IsBool(v))
  {
    return v.cast<bool>();
  }
  if (IsInteger(v))
  {
    const auto i = py::int_(py::reinterpret_borrow<py::object>(v)).cast<long long>();
    if (i == 0 || i == 1)
    {
      return i == 1;
    }
  }
  WrongType(stage, keyword, "True or False (or 0 or 1)", v);
}

int ToInt(const std::string& stage, const std::string& keyword, py::handle v)
{
  if (!IsInteger(v))
  {
    WrongType(stage, keyword, "an integer", v);
  }
  return py::int_(py::reinterpret_borrow<py::object>(v)).cast<int>();
}

double ToDouble(const std::string& stage, const std::string& keyword, py::handle v)
{
  if (IsBool(v) || !(IsInteger(v) || py::isinstance<py::float_>(v) || py::hasattr(v, "__float__")) ||
    py::isinstance<py::str>(v))
  {
    WrongType(stage, keyword, "a number", v);
  }
  return py::float_(py::reinterpret_borrow<py::object>(v)).cast<double>();
}

/// A point or cell array's name: None, "" and "(none)" (ParaView's word) are none.
std::string ToName(const std::string& stage, const std::string& keyword, py::handle v)
{
  if (v.is_none())
  {
    return std::string();
  }
  if (!py::isinstance<py::str>(v))
  {
    WrongType(stage, keyword, "the name of an array (a str) or None", v);
  }
  const std::string name = v.cast<std::string>();
  return name == "(none)" ? std::string() : name;
}

py::object FromName(const std::string& name)
{
  return name.empty() ? py::object(py::none()) : py::object(py::str(name));
}

std::vector<double> ToDoubles(const std::string& stage, const std::string& keyword, py::handle v)
{
  if (py::isinstance<py::str>(v) || !py::hasattr(v, "__iter__"))
  {
    WrongType(stage, keyword, "a sequence of numbers", v);
  }
  std::vector<double> values;
  for (py::handle item : v)
  {
    values.push_back(ToDouble(stage, keyword, item));
  }
  return values;
}

/// An enumeration property: its entries' texts (the plugin XML's), and the
/// spellings also taken for them.
struct EnumEntry
{
  int Value;
  const char* Text;
  std::vector<const char*> Aliases;
};
using EnumTable = std::vector<EnumEntry>;

std::string Squeezed(const std::string& text)
{
  std::string s;
  for (char c : text)
  {
    if (c != ' ' && c != '_' && c != '-')
    {
      s += char(std::tolower(static_cast<unsigned char>(c)));
    }
  }
  return s;
}

int ToEnum(const std::string& stage, const std::string& keyword, const EnumTable& table, py::handle v)
{
  std::string choices;
  for (const EnumEntry& e : table)
  {
    choices += (choices.empty() ? "" : ", ") + std::string("'") + e.Text + "' (" + std::to_string(e.Value) + ")";
  }
  if (IsInteger(v))
  {
    const int value = py::int_(py::reinterpret_borrow<py::object>(v)).cast<int>();
    for (const EnumEntry& e : table)
    {
      if (e.Value == value)
      {
        return value;
      }
    }
    throw py::value_error(stage + "(): " + keyword + " must be one of " + choices + ", not " + std::to_string(value));
  }
  if (!py::isinstance<py::str>(v))
  {
    WrongType(stage, keyword, ("one of " + choices).c_str(), v);
  }
  const std::string text = v.cast<std::string>();
  for (const EnumEntry& e : table)
  {
    if (Squeezed(text) == Squeezed(e.Text))
    {
      return e.Value;
    }
    for (const char* alias : e.Aliases)
    {
      if (Squeezed(text) == Squeezed(alias))
      {
        return e.Value;
      }
    }
  }
  throw py::value_error(stage + "(): " + keyword + " must be one of " + choices + ", not '" + text + "'");
}

py::object FromEnum(const EnumTable& table, int value)
{
  for (const EnumEntry& e : table)
  {
    if (e.Value == value)
    {
      return py::str(e.Text);
    }
  }
  return py::int_(value);
}

// The plugin XML's entries (Plugin/*.xml).
const EnumTable kObjectives = { { int(localremesh::Objective::EAS), "EAS", {} },
  { int(localremesh::Objective::SF), "SF", {} }, { int(localremesh::Objective::NSR), "NSR", {} },
  { int(localremesh::Objective::MinSine), "Min sine of dihedral angles", { "MinSine", "min sine" } } };
const EnumTable kBreakPoints = { { int(localremesh::BreakPoint::Midpoint), "Midpoint", {} },
  { int(localremesh::BreakPoint::Nearest), "Nearest", {} } };
const EnumTable kSolvers = { { int(localremesh::ElasticSolver::Automatic), "Automatic", {} },
  { int(localremesh::ElasticSolver::ConjugateGradient), "ConjugateGradient", { "CG" } },
  { int(localremesh::ElasticSolver::Direct), "Direct", {} } };
const EnumTable kPreconditioners = {
  { int(localremesh::CGPreconditioner::IncompleteCholesky), "IncompleteCholesky", {} },
  { int(localremesh::CGPreconditioner::Diagonal), "Jacobi", { "Diagonal" } },
  { int(localremesh::CGPreconditioner::Multigrid), "AlgebraicMultigrid", { "Multigrid", "AMG" } },
  { int(localremesh::CGPreconditioner::Automatic), "Automatic", {} } };

// ----------------------------------------------------------------------------- option tables
/// One keyword of a stage: the filter property it stands for, what it does,
/// and how it reads and sets the API's option struct O.
template <typename O>
struct Field
{
  std::string Keyword;
  std::string Property; ///< the ParaView filter's (empty: not a filter property)
  std::string Doc;
  std::function<py::object(const O&)> Get;
  std::function<void(O&, const std::string& stage, py::handle)> Set;
  std::string Alias = std::string(); ///< another keyword for it
};

// Field makers: `member` reaches the value from the struct.
template <typename O, typename Member>
Field<O> Bool(const char* keyword, const char* property, const char* doc, Member member)
{
  return { keyword, property, doc, [member](const O& o) { return py::object(py::bool_(member(const_cast<O&>(o)))); },
    [member, keyword](O& o, const std::string& stage, py::handle v) { member(o) = ToBool(stage, keyword, v); } };
}

template <typename O, typename Member>
Field<O> Int(const char* keyword, const char* property, const char* doc, Member member)
{
  return { keyword, property, doc,
    [member](const O& o) { return py::object(py::int_(std::int64_t(member(const_cast<O&>(o))))); },
    [member, keyword](O& o, const std::string& stage, py::handle v) {
      member(o) = static_cast<std::decay_t<decltype(member(o))>>(ToInt(stage, keyword, v));
    } };
}

template <typename O, typename Member>
Field<O> Double(const char* keyword, const char* property, const char* doc, Member member)
{
  return { keyword, property, doc, [member](const O& o) { return py::object(py::float_(member(const_cast<O&>(o)))); },
    [member, keyword](O& o, const std::string& stage, py::handle v) { member(o) = ToDouble(stage, keyword, v); } };
}

template <typename O, typename Member>
Field<O> Name(const char* keyword, const char* property, const char* doc, Member member)
{
  return { keyword, property, doc, [member](const O& o) { return FromName(member(const_cast<O&>(o))); },
    [member, keyword](O& o, const std::string& stage, py::handle v) { member(o) = ToName(stage, keyword, v); } };
}

template <typename O, typename Member>
Field<O> Doubles(const char* keyword, const char* property, const char* doc, Member member)
{
  return { keyword, property, doc,
    [member](const O& o) { return py::object(py::cast(member(const_cast<O&>(o)))); },
    [member, keyword](O& o, const std::string& stage, py::handle v) { member(o) = ToDoubles(stage, keyword, v); } };
}

/// An enumeration stored as the enum E in each of `members` (Local Remesh's
/// Objective sets the reconnection's and the removal's, as the filter does).
template <typename O, typename E, typename... Members>
Field<O> Enum(const char* keyword, const char* property, const char* doc, const EnumTable& table, Members... members)
{
  const auto first = std::get<0>(std::make_tuple(members...));
  return { keyword, property, doc, [first, &table](const O& o) { return FromEnum(table, int(first(const_cast<O&>(o)))); },
    [keyword, &table, members...](O& o, const std::string& stage, py::handle v) {
      const E value = static_cast<E>(ToEnum(stage, keyword, table, v));
      ((members(o) = value), ...);
    } };
}

// Shared doc strings (after the plugin XML's documentation).
const char* const kDocObjective =
  "the quality the stage raises and its repairs must not lower: EAS, SF, NSR or 'Min sine of dihedral angles'";
const char* const kDocSweep = "the rising thresholds of the reconnection sweep (paper 3.1)";
const char* const kDocRing = "largest edge ring tried by edge removal";
const char* const kDocMultiFace = "also remove sandwiched faces (2-3 flips and beyond)";
const char* const kDocImprovement = "a change must raise the local minimum quality by more than this";
const char* const kDocSE = "Type IV threshold: shortest edge / mean edge";
const char* const kDocNE = "Type II threshold: node-edge distance / mean edge";
const char* const kDocEAS = "a tet is degenerate when its EAS is below this";
const char* const kDocEE = "Type I threshold: edge-edge distance / mean edge";
const char* const kDocBreak = "Type I repair's new node: Midpoint or Nearest";
const char* const kDocTryAll = "try every applicable repair and make the best (the Table 2 experiment)";
const char* const kDocPasses = "most removal passes";
const char* const kDocBetween = "reconnect around each pass's repairs";
const char* const kDocEach = "when no repair alone raises the minimum quality, try them with their neighbourhood reconnected";
const char* const kDocRegion =
  "cell array whose value changes across region interfaces, which never change (None: Mesh.regions)";
const char* const kDocThreads = "threads to run on (0: every core); the result does not depend on it";
const char* const kDocRigid = "element layers moving with each moving boundary (0: none)";
const char* const kDocRelax =
  "after the solve, relax the free nodes at tets the motion left below this EAS (0: off)";
const char* const kDocReach = "the solve's reach, times the moving boundary's extent (0: the whole domain)";

using Thresholds = localremesh::ClassificationThresholds;

std::vector<Field<Thresholds>> QualityFields()
{
  using O = Thresholds;
  return { Double<O>("se_threshold", "SEThreshold", kDocSE, [](O& o) -> double& { return o.SE; }),
    Double<O>("ne_threshold", "NEThreshold", kDocNE, [](O& o) -> double& { return o.NE; }),
    Double<O>("eas_threshold", "EASThreshold", kDocEAS, [](O& o) -> double& { return o.EAS; }),
    Double<O>("ee_threshold", "EEThreshold", kDocEE, [](O& o) -> double& { return o.EE; }) };
}

std::vector<Field<api::ReconnectOptions>> ReconnectFields()
{
  using O = api::ReconnectOptions;
  auto sweep = Doubles<O>(
    "threshold_sweep", "ThresholdSweep", kDocSweep, [](O& o) -> auto& { return o.Reconnection.ThresholdSweep; });
  sweep.Alias = "sweep_thresholds";
  return { Enum<O, localremesh::Objective>("objective", "Objective", kDocObjective, kObjectives,
             [](O& o) -> auto& { return o.Reconnection.Quality; }),
    sweep, Int<O>("max_ring_size", "MaxRingSize", kDocRing, [](O& o) -> auto& { return o.Reconnection.MaxRingSize; }),
    Bool<O>("multi_face_removal", "MultiFaceRemoval", kDocMultiFace,
      [](O& o) -> auto& { return o.Reconnection.MultiFaceRemoval; }),
    Double<O>("minimum_improvement", "MinimumImprovement", kDocImprovement,
      [](O& o) -> auto& { return o.Reconnection.MinimumImprovement; }),
    Name<O>("region_array", "RegionArray", kDocRegion, [](O& o) -> auto& { return o.RegionArray; }),
    Int<O>("threads", "", kDocThreads, [](O& o) -> auto& { return o.Parallel.Count; }) };
}

/// The removal's properties of Remove Degenerate Tets and Local Remesh
/// (vtkLocalRemeshOptions::Removal); `removal` reaches the struct, `objective`
/// also sets these (Local Remesh: the reconnection's too).
template <typename O, typename Removal>
std::vector<Field<O>> RemovalFields(Removal removal)
{
  return { Double<O>("se_threshold", "SEThreshold", kDocSE, [removal](O& o) -> auto& { return removal(o).Thresholds.SE; }),
    Double<O>("ne_threshold", "NEThreshold", kDocNE, [removal](O& o) -> auto& { return removal(o).Thresholds.NE; }),
    Double<O>("eas_threshold", "EASThreshold", kDocEAS, [removal](O& o) -> auto& { return removal(o).Thresholds.EAS; }),
    Double<O>("ee_threshold", "EEThreshold", kDocEE, [removal](O& o) -> auto& { return removal(o).Thresholds.EE; }),
    Enum<O, localremesh::BreakPoint>("type_i_break_point", "TypeIBreakPoint", kDocBreak, kBreakPoints,
      [removal](O& o) -> auto& { return removal(o).TypeIBreakPoint; }),
    Bool<O>("try_all_repairs", "TryAllRepairs", kDocTryAll, [removal](O& o) -> auto& { return removal(o).TryAllRepairs; }),
    Int<O>("max_passes", "MaxPasses", kDocPasses, [removal](O& o) -> auto& { return removal(o).MaxPasses; }),
    Double<O>("polish_below", "PolishBelow",
      "beyond the paper: tets not degenerate but with EAS below this get the repairs that need no type (0: off)",
      [removal](O& o) -> auto& { return removal(o).PolishBelow; }),
    Bool<O>("flip_planar_boundary", "FlipPlanarBoundary",
      "beyond the paper: the reconnections may also flip, and the last resorts split, edges of planar boundary "
      "patches (the same surface)",
      [removal](O& o) -> auto& { return removal(o).FlipPlanarBoundary; }),
    Bool<O>("reconnect_between_passes", "ReconnectBetweenPasses", kDocBetween,
      [removal](O& o) -> auto& { return removal(o).ReconnectBetweenPasses; }),
    Bool<O>("reconnect_each_repair", "ReconnectEachRepair", kDocEach,
      [removal](O& o) -> auto& { return removal(o).ReconnectEachRepair; }) };
}

std::vector<Field<api::RemoveOptions>> RemoveFields()
{
  using O = api::RemoveOptions;
  auto removal = [](O& o) -> auto& { return o.Removal; };
  std::vector<Field<O>> fields = { Enum<O, localremesh::Objective>(
    "objective", "Objective", kDocObjective, kObjectives, [](O& o) -> auto& { return o.Removal.Quality; }) };
  for (auto& f : RemovalFields<O>(removal))
  {
    fields.push_back(std::move(f));
  }
  fields.push_back(Name<O>("region_array", "RegionArray", kDocRegion, [](O& o) -> auto& { return o.RegionArray; }));
  fields.push_back(Int<O>("threads", "", kDocThreads, [](O& o) -> auto& { return o.Parallel.Count; }));
  return fields;
}

/// Pseudo-Elastic Deform's motion properties; `motion` reaches a MeshMotionOptions.
std::vector<Field<api::DeformOptions>> DeformFields()
{
  using O = api::DeformOptions;
  auto displacement = Name<O>("displacement", "DisplacementArray",
    "the point array (3 components) of the prescribed displacements of the boundary and interface nodes",
    [](O& o) -> auto& { return o.Displacement; });
  displacement.Alias = "displacement_array";
  return { displacement,
    Name<O>("region_array", "RegionArray", kDocRegion, [](O& o) -> auto& { return o.RegionArray; }),
    Int<O>("rigid_layers", "RigidLayers", kDocRigid, [](O& o) -> auto& { return o.Motion.RigidLayers; }),
    Double<O>("relax_below", "RelaxBelow", kDocRelax, [](O& o) -> auto& { return o.Motion.Relaxation.Below; }),
    Double<O>("motion_reach", "MotionReach", kDocReach, [](O& o) -> auto& { return o.Motion.Reach; }),
    Enum<O, localremesh::ElasticSolver>("solver", "Solver",
      "Automatic (Direct for few free nodes, else CG), ConjugateGradient or Direct", kSolvers,
      [](O& o) -> auto& { return o.Motion.Solve.Solver; }),
    Enum<O, localremesh::CGPreconditioner>("preconditioner", "Preconditioner",
      "CG's preconditioner: Automatic, Jacobi, IncompleteCholesky or AlgebraicMultigrid", kPreconditioners,
      [](O& o) -> auto& { return o.Motion.Solve.Preconditioner; }),
    Double<O>("tolerance", "Tolerance", "CG's relative residual |b - Ax| / |b| to stop at",
      [](O& o) -> auto& { return o.Motion.Solve.Tolerance; }),
    Int<O>("max_iterations", "MaxIterations", "most CG iterations",
      [](O& o) -> auto& { return o.Motion.Solve.MaxIterations; }),
    Bool<O>("warm_start", "WarmStart", "CG starts from the displacement array's values at the free nodes",
      [](O& o) -> auto& { return o.Motion.Solve.WarmStart; }),
    Double<O>("stiffening_exponent", "StiffeningExponent",
      "chi: each element's stiffness times (V_mean / |V|)^chi (0: off)",
      [](O& o) -> auto& { return o.Motion.Solve.StiffeningExponent; }),
    Int<O>("threads", "", kDocThreads, [](O& o) -> auto& { return o.Parallel.Count; }) };
}

/// Local Remesh's properties (vtkLocalRemesh::RunPiece's mapping).
std::vector<Field<api::RemeshOptions>> RemeshFields()
{
  using O = api::RemeshOptions;
  auto sweep = Doubles<O>(
    "threshold_sweep", "ThresholdSweep", kDocSweep, [](O& o) -> auto& { return o.Remesh.Reconnection.ThresholdSweep; });
  sweep.Alias = "sweep_thresholds";
  std::vector<Field<O>> fields = {
    Enum<O, localremesh::Objective>("objective", "Objective", kDocObjective, kObjectives,
      [](O& o) -> auto& { return o.Remesh.Reconnection.Quality; }, [](O& o) -> auto& { return o.Remesh.Removal.Quality; }),
    sweep,
    Int<O>("max_ring_size", "MaxRingSize", kDocRing, [](O& o) -> auto& { return o.Remesh.Reconnection.MaxRingSize; }),
    Bool<O>("multi_face_removal", "MultiFaceRemoval", kDocMultiFace,
      [](O& o) -> auto& { return o.Remesh.Reconnection.MultiFaceRemoval; }),
    Double<O>("minimum_improvement", "MinimumImprovement", kDocImprovement,
      [](O& o) -> auto& { return o.Remesh.Reconnection.MinimumImprovement; }) };
  for (auto& f : RemovalFields<O>([](O& o) -> auto& { return o.Remesh.Removal; }))
  {
    fields.push_back(std::move(f));
  }
  const std::vector<Field<O>> rest = {
    Bool<O>("keep_size", "KeepSize", "split long and collapse short edges against the target size",
      [](O& o) -> auto& { return o.Remesh.KeepSize; }),
    Name<O>("size_array", "SizeArray",
      "point array of target edge lengths (None: the carried TargetSize, else the mesh's own edge lengths)",
      [](O& o) -> auto& { return o.SizeArray; }),
    Bool<O>("size_from_mesh", "SizeFromMesh",
      "with size_array None: the targets from the mesh even when it carries TargetSize",
      [](O& o) -> auto& { return o.SizeFromMesh; }),
    Double<O>("split_above", "SplitAbove", "split an edge longer than this multiple of its target length",
      [](O& o) -> auto& { return o.Remesh.Size.SplitAbove; }),
    Double<O>("collapse_below", "CollapseBelow",
      "collapse an edge shorter than this multiple of its target length (at most half of split_above)",
      [](O& o) -> auto& { return o.Remesh.Size.CollapseBelow; }),
    Bool<O>("place_new_nodes", "PlaceNewNodes",
      "beyond the paper: a split that lowers the local minimum at the midpoint places its new node for quality",
      [](O& o) -> auto& { return o.Remesh.Size.PlaceNewNodes; }),
    Int<O>("max_iterations", "MaxIterations", "most rounds of remove, size, reconnect",
      [](O& o) -> auto& { return o.Remesh.MaxIterations; }),
    Name<O>("displacement_array", "DisplacementArray",
      "point array (3 components) of the step's boundary motion, applied inside in substeps parts (None: none)",
      [](O& o) -> auto& { return o.DisplacementArray; }),
    Int<O>("substeps", "Substeps", "parts of the motion (0: automatic, up to 16)",
      [](O& o) -> auto& { return o.Motion.Substeps; }),
    Int<O>("rigid_layers", "RigidLayers", kDocRigid, [](O& o) -> auto& { return o.Motion.Motion.RigidLayers; }),
    Double<O>("relax_below", "RelaxBelow", kDocRelax, [](O& o) -> auto& { return o.Motion.Motion.Relaxation.Below; }),
    Double<O>("motion_reach", "MotionReach", kDocReach, [](O& o) -> auto& { return o.Motion.Motion.Reach; }),
    Name<O>("region_array", "RegionArray", kDocRegion, [](O& o) -> auto& { return o.RegionArray; }),
    Int<O>("threads", "", kDocThreads, [](O& o) -> auto& { return o.Parallel.Count; }) };
  fields.insert(fields.end(), rest.begin(), rest.end());
  return fields;
}

template <typename O>
O Options(const std::string& stage, const std::vector<Field<O>>& fields, const py::dict& given)
{
  O o;
  std::vector<std::string> seen;
  for (auto item : given)
  {
    const std::string keyword = py::str(item.first);
    auto f = std::find_if(fields.begin(), fields.end(),
      [&keyword](const Field<O>& f) { return f.Keyword == keyword || (!f.Alias.empty() && f.Alias == keyword); });
    if (f == fields.end())
    {
      throw py::type_error(stage + "() got an unexpected keyword argument '" + keyword + "'");
    }
    if (std::find(seen.begin(), seen.end(), f->Keyword) != seen.end())
    {
      throw py::type_error(stage + "() got " + f->Keyword + " twice (" + f->Alias + " is another name for it)");
    }
    seen.push_back(f->Keyword);
    if (!item.second.is_none()) // None: the default
    {
      f->Set(o, stage, item.second);
    }
  }
  return o;
}

/// keyword -> (default, property, doc, alias) of a stage's table.
template <typename O>
py::dict Describe(const std::vector<Field<O>>& fields)
{
  const O defaults;
  py::dict d;
  for (const Field<O>& f : fields)
  {
    d[py::str(f.Keyword)] = py::make_tuple(f.Get(defaults), f.Property, f.Doc, f.Alias);
  }
  return d;
}

// ----------------------------------------------------------------------------- meshes
std::string TypeName(py::handle h)
{
  return py::str(py::type::handle_of(h).attr("__name__"));
}

api::DataArray ToDataArray(const std::string& where, const std::string& name, py::handle value, std::size_t tuples)
{
  py::array a = py::array::ensure(value);
  if (!a)
  {
    throw api::InputError(where + " '" + name + "' is not an array (" + TypeName(value) + ")");
  }
  const char kind = a.dtype().kind();
  if (kind != 'f' && kind != 'i' && kind != 'u' && kind != 'b')
  {
    throw api::InputError(where + " '" + name + "' holds " + std::string(py::str(a.dtype())) + ", not numbers");
  }
  if (a.ndim() < 1 || std::size_t(a.shape(0)) != tuples)
  {
    throw api::InputError(where + " '" + name + "' has " + (a.ndim() < 1 ? std::string("no") : std::to_string(a.shape(0))) +
      " tuples for " + std::to_string(tuples) + (where == "point array" ? " points" : " tets"));
  }
  py::ssize_t components = 1;
  for (py::ssize_t d = 1; d < a.ndim(); ++d)
  {
    components *= a.shape(d);
  }
  if (components < 1)
  {
    throw api::InputError(where + " '" + name + "' has no components");
  }
  const auto values = py::array_t<double, py::array::c_style | py::array::forcecast>::ensure(a);
  api::DataArray out;
  out.Name = name;
  out.Components = int(components);
  out.Integral = kind != 'f';
  out.Values.assign(values.data(), values.data() + values.size());
  return out;
}

py::array FromDataArray(const api::DataArray& a)
{
  const std::size_t tuples = a.Tuples();
  std::vector<py::ssize_t> shape = { py::ssize_t(tuples) };
  if (a.Components != 1)
  {
    shape.push_back(a.Components);
  }
  if (a.Integral)
  {
    py::array_t<std::int64_t> out(shape);
    std::int64_t* p = out.mutable_data();
    for (std::size_t i = 0; i < tuples * std::size_t(a.Components); ++i)
    {
      p[i] = std::int64_t(std::llround(a.Values[i]));
    }
    return std::move(out);
  }
  py::array_t<double> out(shape);
  std::copy(a.Values.begin(), a.Values.begin() + tuples * std::size_t(a.Components), out.mutable_data());
  return std::move(out);
}

api::ArrayMesh ToArrayMesh(const py::array_t<double, py::array::c_style | py::array::forcecast>& points,
  const py::array_t<std::int64_t, py::array::c_style | py::array::forcecast>& tets, const py::object& regions,
  const py::dict& pointData, const py::dict& cellData)
{
  if (points.ndim() != 2 || points.shape(1) != 3)
  {
    throw api::InputError("points must be an (n, 3) array");
  }
  if (tets.ndim() != 2 || tets.shape(1) != 4)
  {
    throw api::InputError("tets must be an (m, 4) array of point ids");
  }
  api::ArrayMesh mesh;
  const std::size_t n = std::size_t(points.shape(0)), m = std::size_t(tets.shape(0));
  mesh.Points.resize(n);
  std::memcpy(mesh.Points.data(), points.data(), n * sizeof(localremesh::Vec3));
  mesh.Tets.resize(m);
  std::memcpy(mesh.Tets.data(), tets.data(), m * 4 * sizeof(std::int64_t));
  if (!regions.is_none())
  {
    const auto r = py::array_t<std::int64_t, py::array::c_style | py::array::forcecast>::ensure(regions);
    if (!r || r.ndim() != 1 || std::size_t(r.shape(0)) != m)
    {
      throw api::InputError("regions must be one integer per tet (" + std::to_string(m) + ")");
    }
    mesh.Regions.assign(r.data(), r.data() + m);
  }
  for (auto item : pointData)
  {
    mesh.PointData.push_back(ToDataArray("point array", py::str(item.first), item.second, n));
  }
  for (auto item : cellData)
  {
    const std::string name = py::str(item.first);
    if (name == kSweepMemory)
    {
      const auto memory = py::array_t<std::uint64_t, py::array::c_style | py::array::forcecast>::ensure(item.second);
      if (!memory || memory.ndim() != 1 || std::size_t(memory.shape(0)) != m)
      {
        throw api::InputError("cell array 'SweepMemory' must be one unsigned 64-bit integer per tet");
      }
      mesh.SweepMemory.assign(memory.data(), memory.data() + m);
      continue;
    }
    mesh.CellData.push_back(ToDataArray("cell array", name, item.second, m));
  }
  return mesh;
}

py::dict FromSummary(const api::Summary& summary)
{
  py::dict out;
  for (const api::SummaryEntry& e : summary)
  {
    py::dict values;
    for (std::size_t i = 0; i < e.Values.size(); ++i)
    {
      py::object key = i < e.Components.size() && !e.Components[i].empty() ? py::object(py::str(e.Components[i]))
                                                                          : py::object(py::int_(i));
      values[key] = e.Integral ? py::object(py::int_(std::llround(e.Values[i]))) : py::object(py::float_(e.Values[i]));
    }
    out[py::str(e.Name)] = values;
  }
  return out;
}

/// (points, tets, regions or None, point_data, cell_data, summary)
py::tuple FromArrayMesh(const api::ArrayMesh& mesh)
{
  const std::size_t n = mesh.Points.size(), m = mesh.Tets.size();
  py::array_t<double> points({ py::ssize_t(n), py::ssize_t(3) });
  std::memcpy(points.mutable_data(), mesh.Points.data(), n * sizeof(localremesh::Vec3));
  py::array_t<std::int64_t> tets({ py::ssize_t(m), py::ssize_t(4) });
  std::memcpy(tets.mutable_data(), mesh.Tets.data(), m * 4 * sizeof(std::int64_t));
  py::object regions = py::none();
  if (!mesh.Regions.empty())
  {
    py::array_t<std::int64_t> r(py::ssize_t(mesh.Regions.size()));
    std::copy(mesh.Regions.begin(), mesh.Regions.end(), r.mutable_data());
    regions = std::move(r);
  }
  py::dict pointData, cellData;
  for (const api::DataArray& a : mesh.PointData)
  {
    pointData[py::str(a.Name)] = FromDataArray(a);
  }
  for (const api::DataArray& a : mesh.CellData)
  {
    cellData[py::str(a.Name)] = FromDataArray(a);
  }
  if (!mesh.SweepMemory.empty())
  {
    py::array_t<std::uint64_t> memory(py::ssize_t(mesh.SweepMemory.size()));
    std::copy(mesh.SweepMemory.begin(), mesh.SweepMemory.end(), memory.mutable_data());
    cellData[py::str(kSweepMemory)] = std::move(memory);
  }
  return py::make_tuple(points, tets, regions, pointData, cellData, FromSummary(mesh.Report));
}

// ----------------------------------------------------------------------------- stages
template <typename O, typename Stage>
py::tuple RunStage(const std::string& name, const std::vector<Field<O>>& fields, Stage stage, const py::dict& options,
  const api::ArrayMesh& mesh)
{
  const O o = Options(name, fields, options);
  api::ArrayMesh out;
  {
    py::gil_scoped_release release;
    out = stage(mesh, o);
  }
  return FromArrayMesh(out);
}

const char* const kStages[] = { "quality", "reconnect", "remove_degenerate", "pseudo_elastic_deform", "local_remesh" };

py::tuple Run(const std::string& stage, const py::array_t<double, py::array::c_style | py::array::forcecast>& points,
  const py::array_t<std::int64_t, py::array::c_style | py::array::forcecast>& tets, const py::object& regions,
  const py::dict& pointData, const py::dict& cellData, const py::dict& options)
{
  const api::ArrayMesh mesh = ToArrayMesh(points, tets, regions, pointData, cellData);
  if (stage == "quality")
  {
    return RunStage(stage, QualityFields(), &api::ComputeQuality, options, mesh);
  }
  if (stage == "reconnect")
  {
    return RunStage(stage, ReconnectFields(), &api::Reconnect, options, mesh);
  }
  if (stage == "remove_degenerate")
  {
    return RunStage(stage, RemoveFields(), &api::RemoveDegenerateTets, options, mesh);
  }
  if (stage == "pseudo_elastic_deform")
  {
    return RunStage(stage, DeformFields(), &api::PseudoElasticDeform, options, mesh);
  }
  if (stage == "local_remesh")
  {
    return RunStage(stage, RemeshFields(), &api::LocalRemesh, options, mesh);
  }
  throw py::value_error("no stage '" + stage + "'");
}

using Points = py::array_t<double, py::array::c_style | py::array::forcecast>;
using Tets = py::array_t<std::int64_t, py::array::c_style | py::array::forcecast>;

/// Check Mesh Invariants between two meshes; None for an option: its default.
py::dict CheckInvariants(const Points& points0, const Tets& tets0, const py::object& regions0, const py::dict& pointData0,
  const py::dict& cellData0, const Points& points1, const Tets& tets1, const py::object& regions1,
  const py::dict& pointData1, const py::dict& cellData1, const py::object& regionArray,
  const py::object& originalPointIdArray, const py::object& allowMovedNodes, const py::object& volumeTolerance,
  const py::object& planarPatchesMayChange)
{
  const api::ArrayMesh before = ToArrayMesh(points0, tets0, regions0, pointData0, cellData0);
  const api::ArrayMesh after = ToArrayMesh(points1, tets1, regions1, pointData1, cellData1);
  api::InvariantOptions o;
  o.RegionArray = regionArray.is_none() ? o.RegionArray : regionArray.cast<std::string>();
  o.OriginalPointIdArray = originalPointIdArray.is_none() ? o.OriginalPointIdArray : originalPointIdArray.cast<std::string>();
  o.AllowMovedNodes = allowMovedNodes.is_none() ? o.AllowMovedNodes : allowMovedNodes.cast<bool>();
  o.VolumeTolerance = volumeTolerance.is_none() ? o.VolumeTolerance : volumeTolerance.cast<double>();
  o.PlanarPatchesMayChange =
    planarPatchesMayChange.is_none() ? o.PlanarPatchesMayChange : planarPatchesMayChange.cast<bool>();
  api::InvariantCheck check;
  {
    py::gil_scoped_release release;
    check = api::CheckInvariants(before, after, o);
  }
  const localremesh::InvariantReport& r = check.Report;
  py::dict out;
  out["passed"] = check.Passed();
  out["violations"] = check.Violations;
  out["kept"] = r.PointsKept;
  out["moved"] = r.PointsMoved;
  out["created"] = r.PointsCreated;
  out["deleted"] = r.PointsDeleted;
  out["volume"] = py::make_tuple(r.VolumeBefore, r.VolumeAfter);
  out["inverted"] = py::make_tuple(r.InvertedBefore, r.InvertedAfter);
  return out;
}

py::dict StageOptions(const std::string& stage)
{
  if (stage == "quality")
  {
    return Describe(QualityFields());
  }
  if (stage == "reconnect")
  {
    return Describe(ReconnectFields());
  }
  if (stage == "remove_degenerate")
  {
    return Describe(RemoveFields());
  }
  if (stage == "pseudo_elastic_deform")
  {
    return Describe(DeformFields());
  }
  if (stage == "local_remesh")
  {
    return Describe(RemeshFields());
  }
  throw py::value_error("no stage '" + stage + "'");
}
} // namespace

PYBIND11_MODULE(_core, m)
{
  m.doc() = "The LocalRemesh core's stages (Api/Stages.h); use the package localremesh.";
  py::register_exception<api::InputError>(m, "InputError", PyExc_ValueError);
  m.attr("STAGES") = py::make_tuple(kStages[0], kStages[1], kStages[2], kStages[3], kStages[4]);
  m.def("options", &StageOptions, py::arg("stage"),
    "keyword -> (default, filter property, doc, alias) of a stage's options; the defaults are the core's");
  m.def("run", &Run, py::arg("stage"), py::arg("points"), py::arg("tets"), py::arg("regions"), py::arg("point_data"),
    py::arg("cell_data"), py::arg("options"),
    "Runs a stage on a mesh; returns (points, tets, regions, point_data, cell_data, summary).");
  m.def("check_invariants", &CheckInvariants, "Check Mesh Invariants between two meshes (as run's arrays).");
  // the texts of each enumerated option, in the order of their values (the plugin XML's entries)
  py::dict choices;
  for (const auto& [keyword, table] : { std::pair{ "objective", &kObjectives }, std::pair{ "type_i_break_point", &kBreakPoints },
         std::pair{ "solver", &kSolvers }, std::pair{ "preconditioner", &kPreconditioners } })
  {
    EnumTable sorted = *table;
    std::sort(sorted.begin(), sorted.end(), [](const EnumEntry& a, const EnumEntry& b) { return a.Value < b.Value; });
    py::list texts;
    for (const EnumEntry& e : sorted)
    {
      texts.append(e.Text);
    }
    choices[keyword] = texts;
  }
  m.attr("CHOICES") = choices;
}
