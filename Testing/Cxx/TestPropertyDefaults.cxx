// One source for each default: every property of the server-manager XML files
// has, as its default_values, what the filter starts with, which is the core's
// default (the filters read them from the core's option structs). And every
// property's label, spaces removed, is its name: ParaView builds the pvpython
// name from the label, so a label changes scripts unless it spells the name.
// The Objective menus list the core's objectives by the core's names.
#include "vtkCheckMeshInvariants.h"
#include "vtkComputeEENEQuality.h"
#include "vtkLocalRemesh.h"
#include "vtkNew.h"
#include "vtkPseudoElasticDeform.h"
#include "vtkReconnectDPFlips.h"
#include "vtkRemoveDegenerateTets.h"
#include "vtkSmartPointer.h"
#include "vtkXMLDataElement.h"
#include "vtkXMLUtilities.h"

#include "Quality/QualityObjective.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <functional>
#include <map>
#include <sstream>
#include <string>
#include <vector>

namespace
{
using Getter = std::function<std::vector<double>()>;

template <typename T>
std::vector<double> One(T value)
{
  return { static_cast<double>(value) };
}

template <typename F>
std::vector<double> Sweep(F* filter)
{
  std::vector<double> values;
  for (int i = 0; i < filter->GetNumberOfSweepThresholds(); ++i)
  {
    values.push_back(filter->GetSweepThreshold(i));
  }
  return values;
}

std::vector<double> Numbers(const char* text)
{
  std::vector<double> values;
  std::istringstream in(text ? text : "");
  for (double x; in >> x;)
  {
    values.push_back(x);
  }
  return values;
}

std::string WithoutSpaces(std::string text)
{
  text.erase(std::remove(text.begin(), text.end(), ' '), text.end());
  return text;
}
} // namespace

TEST(PropertyDefaults, XMLDefaultsAreTheFiltersAndTheCores)
{
  vtkNew<vtkComputeEENEQuality> quality;
  vtkNew<vtkReconnectDPFlips> reconnect;
  vtkNew<vtkRemoveDegenerateTets> remove;
  vtkNew<vtkLocalRemesh> remesh;
  vtkNew<vtkPseudoElasticDeform> deform;
  vtkNew<vtkCheckMeshInvariants> check;
  // the thresholds of a stage, by their property names
  const auto thresholds = [](auto* f) {
    return std::map<std::string, Getter>{ { "SEThreshold", [f] { return One(f->GetSEThreshold()); } },
      { "NEThreshold", [f] { return One(f->GetNEThreshold()); } },
      { "EASThreshold", [f] { return One(f->GetEASThreshold()); } },
      { "EEThreshold", [f] { return One(f->GetEEThreshold()); } } };
  };
  const auto repairs = [](auto* f) {
    return std::map<std::string, Getter>{ { "TypeIBreakPoint", [f] { return One(f->GetTypeIBreakPoint()); } },
      { "TryAllRepairs", [f] { return One(f->GetTryAllRepairs()); } },
      { "MaxPasses", [f] { return One(f->GetMaxPasses()); } },
      { "PolishBelow", [f] { return One(f->GetPolishBelow()); } },
      { "FlipPlanarBoundary", [f] { return One(f->GetFlipPlanarBoundary()); } },
      { "ReconnectBetweenPasses", [f] { return One(f->GetReconnectBetweenPasses()); } },
      { "ReconnectEachRepair", [f] { return One(f->GetReconnectEachRepair()); } } };
  };
  const auto sweep = [](auto* f) {
    return std::map<std::string, Getter>{ { "Objective", [f] { return One(f->GetObjective()); } },
      { "ThresholdSweep", [f] { return Sweep(f); } }, { "MaxRingSize", [f] { return One(f->GetMaxRingSize()); } },
      { "MultiFaceRemoval", [f] { return One(f->GetMultiFaceRemoval()); } },
      { "MinimumImprovement", [f] { return One(f->GetMinimumImprovement()); } } };
  };
  const auto merged = [](std::initializer_list<std::map<std::string, Getter>> parts) {
    std::map<std::string, Getter> all;
    for (const auto& part : parts)
    {
      all.insert(part.begin(), part.end());
    }
    return all;
  };
  auto* rm = remesh.GetPointer();
  auto* rc = reconnect.GetPointer();
  auto* rd = remove.GetPointer();
  auto* df = deform.GetPointer();
  auto* ck = check.GetPointer();
  auto* q = quality.GetPointer();
  std::map<std::string, std::map<std::string, Getter>> filters = {
    { "ComputeEENEQuality",
      merged({ thresholds(q), { { "CheckConformity", [q] { return One(q->GetCheckConformity()); } } } }) },
    { "ReconnectDPFlips",
      merged({ sweep(rc),
        { { "RecordChanges", [rc] { return One(rc->GetRecordChanges()); } },
          { "SeamRings", [rc] { return One(rc->GetSeamRings()); } } } }) },
    { "RemoveDegenerateTets",
      merged({ thresholds(rd), repairs(rd),
        { { "Objective", [rd] { return One(rd->GetObjective()); } },
          { "CompareRepairs", [rd] { return One(rd->GetCompareRepairs()); } },
          { "SeamRings", [rd] { return One(rd->GetSeamRings()); } } } }) },
    { "LocalRemesh",
      merged({ thresholds(rm), repairs(rm), sweep(rm),
        { { "KeepSize", [rm] { return One(rm->GetKeepSize()); } },
          { "SizeFromMesh", [rm] { return One(rm->GetSizeFromMesh()); } },
          { "SplitAbove", [rm] { return One(rm->GetSplitAbove()); } },
          { "CollapseBelow", [rm] { return One(rm->GetCollapseBelow()); } },
          { "PlaceNewNodes", [rm] { return One(rm->GetPlaceNewNodes()); } },
          { "MaxIterations", [rm] { return One(rm->GetMaxIterations()); } },
          { "Substeps", [rm] { return One(rm->GetSubsteps()); } },
          { "RigidLayers", [rm] { return One(rm->GetRigidLayers()); } },
          { "RelaxBelow", [rm] { return One(rm->GetRelaxBelow()); } },
          { "MotionReach", [rm] { return One(rm->GetMotionReach()); } },
          { "SeamRings", [rm] { return One(rm->GetSeamRings()); } } } }) },
    { "PseudoElasticDeform",
      { { "RigidLayers", [df] { return One(df->GetRigidLayers()); } },
        { "RelaxBelow", [df] { return One(df->GetRelaxBelow()); } },
        { "MotionReach", [df] { return One(df->GetMotionReach()); } },
        { "Solver", [df] { return One(df->GetSolver()); } },
        { "Preconditioner", [df] { return One(df->GetPreconditioner()); } },
        { "Tolerance", [df] { return One(df->GetTolerance()); } },
        { "MaxIterations", [df] { return One(df->GetMaxIterations()); } },
        { "WarmStart", [df] { return One(df->GetWarmStart()); } },
        { "StiffeningExponent", [df] { return One(df->GetStiffeningExponent()); } } } },
    { "CheckMeshInvariants",
      { { "AllowMovedNodes", [ck] { return One(ck->GetAllowMovedNodes()); } },
        { "VolumeTolerance", [ck] { return One(ck->GetVolumeTolerance()); } },
        { "PlanarPatchesMayChange", [ck] { return One(ck->GetPlanarPatchesMayChange()); } } } },
  };

  int compared = 0;
  for (const char* file : { "ComputeEENEQuality", "ReconnectDPFlips", "RemoveDegenerateTets", "LocalRemesh",
         "PseudoElasticDeform", "CheckMeshInvariants" })
  {
    const std::string path = std::string(LOCALREMESH_PLUGIN_XML_DIR) + "/" + file + ".xml";
    vtkSmartPointer<vtkXMLDataElement> root =
      vtkSmartPointer<vtkXMLDataElement>::Take(vtkXMLUtilities::ReadElementFromFile(path.c_str()));
    ASSERT_NE(root, nullptr) << path;
    vtkXMLDataElement* proxy = root->LookupElementWithName("SourceProxy");
    ASSERT_NE(proxy, nullptr) << path;
    const std::string name = proxy->GetAttribute("name");
    auto& getters = filters.at(name);
    for (int i = 0; i < proxy->GetNumberOfNestedElements(); ++i)
    {
      vtkXMLDataElement* property = proxy->GetNestedElement(i);
      const std::string tag = property->GetName();
      if (tag.find("VectorProperty") == std::string::npos || !property->GetAttribute("name"))
      {
        continue;
      }
      const std::string pname = property->GetAttribute("name");
      const char* label = property->GetAttribute("label");
      EXPECT_TRUE(label) << name << "." << pname << " has no label";
      if (label)
      {
        EXPECT_EQ(WithoutSpaces(label), pname) << name << "." << pname << ": the label changes the pvpython name";
      }
      EXPECT_TRUE(property->FindNestedElementWithName("Documentation")) << name << "." << pname << " is undocumented";
      if (pname == "Objective")
      {
        vtkXMLDataElement* entries = property->FindNestedElementWithName("EnumerationDomain");
        ASSERT_NE(entries, nullptr) << name << ".Objective has no menu";
        EXPECT_EQ(entries->GetNumberOfNestedElements(), localremesh::kNumberOfObjectives) << name;
        for (int e = 0; e < entries->GetNumberOfNestedElements(); ++e)
        {
          vtkXMLDataElement* entry = entries->GetNestedElement(e);
          const auto objective = static_cast<localremesh::Objective>(std::stoi(entry->GetAttribute("value")));
          EXPECT_STREQ(entry->GetAttribute("text"), localremesh::ObjectiveName(objective)) << name << ".Objective";
        }
      }
      if (tag == "StringVectorProperty")
      {
        continue; // array names: no numeric default to compare
      }
      ASSERT_TRUE(getters.count(pname)) << name << "." << pname << " is not in this test";
      EXPECT_EQ(Numbers(property->GetAttribute("default_values")), getters.at(pname)())
        << name << "." << pname << ": the XML default is not the filter's";
      ++compared;
    }
  }
  EXPECT_GT(compared, 40);
}
