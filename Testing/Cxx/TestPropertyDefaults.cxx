// One source for each default: every property of the server-manager XML files
// has, as its default_values, what the filter starts with, which is the core's
// default (the filters read them from the core's option structs). And every
// property's label, spaces removed, is its name: ParaView builds the pvpython
// name from the label, so a label changes scripts unless it spells the name.
// The Objective menus list the core's objectives by the core's names. And the
// range a property's XML domain shows is the range its setter clamps to.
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
template <typename T>
std::vector<double> One(T value)
{
  return { static_cast<double>(value) };
}

/// A property of a filter: its value, and (a single number) setting it.
struct Access
{
  std::function<std::vector<double>()> Get;
  std::function<void(double)> Set;
};
using Properties = std::map<std::string, Access>;
#define PROPERTY(f, Name)                                                                          \
  {                                                                                                \
    #Name, Access                                                                                  \
    {                                                                                              \
      [f] { return One(f->Get##Name()); },                                                         \
        [f](double x) { f->Set##Name(static_cast<decltype(f->Get##Name())>(x)); }                  \
    }                                                                                              \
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

/// Every stage, and its numeric properties by name (the filters' own getters and setters).
struct Stages
{
  Stages();
  std::map<std::string, Properties> Filters;
  vtkNew<vtkComputeEENEQuality> Quality;
  vtkNew<vtkReconnectDPFlips> Reconnect;
  vtkNew<vtkRemoveDegenerateTets> Remove;
  vtkNew<vtkLocalRemesh> Remesh;
  vtkNew<vtkPseudoElasticDeform> Deform;
  vtkNew<vtkCheckMeshInvariants> Check;
};

Stages::Stages()
{
  // the thresholds of a stage, by their property names
  const auto thresholds = [](auto* f) {
    return Properties{ PROPERTY(f, SEThreshold),
      PROPERTY(f, NEThreshold),
      PROPERTY(f, EASThreshold),
      PROPERTY(f, EEThreshold) };
  };
  const auto repairs = [](auto* f) {
    return Properties{ PROPERTY(f, TypeIBreakPoint),
      PROPERTY(f, TryAllRepairs),
      PROPERTY(f, MaxPasses),
      PROPERTY(f, PolishBelow),
      PROPERTY(f, FlipPlanarBoundary),
      PROPERTY(f, ReconnectBetweenPasses),
      PROPERTY(f, ReconnectEachRepair) };
  };
  const auto sweep = [](auto* f) {
    return Properties{ PROPERTY(f, Objective),
      { "ThresholdSweep", { [f] { return Sweep(f); }, nullptr } }, PROPERTY(f, MaxRingSize),
      PROPERTY(f, MultiFaceRemoval),
      PROPERTY(f, MinimumImprovement) };
  };
  const auto merged = [](std::initializer_list<Properties> parts) {
    Properties all;
    for (const auto& part : parts)
    {
      all.insert(part.begin(), part.end());
    }
    return all;
  };
  auto* rm = this->Remesh.GetPointer();
  auto* rc = this->Reconnect.GetPointer();
  auto* rd = this->Remove.GetPointer();
  auto* df = this->Deform.GetPointer();
  auto* ck = this->Check.GetPointer();
  auto* q = this->Quality.GetPointer();
  this->Filters = {
    { "ComputeEENEQuality",
      merged({ thresholds(q), { PROPERTY(q, CheckConformity) } }) },
    { "ReconnectDPFlips",
      merged({ sweep(rc),
        { PROPERTY(rc, RecordChanges),
          PROPERTY(rc, SeamRings) } }) },
    { "RemoveDegenerateTets",
      merged({ thresholds(rd), repairs(rd),
        { PROPERTY(rd, Objective),
          PROPERTY(rd, CompareRepairs),
          PROPERTY(rd, SeamRings) } }) },
    { "LocalRemesh",
      merged({ thresholds(rm), repairs(rm), sweep(rm),
        { PROPERTY(rm, KeepSize),
          PROPERTY(rm, SizeFromMesh),
          PROPERTY(rm, SplitAbove),
          PROPERTY(rm, CollapseBelow),
          PROPERTY(rm, PlaceNewNodes),
          PROPERTY(rm, MaxIterations),
          PROPERTY(rm, Substeps),
          PROPERTY(rm, RigidLayers),
          PROPERTY(rm, RelaxBelow),
          PROPERTY(rm, MotionReach),
          PROPERTY(rm, SeamRings) } }) },
    { "PseudoElasticDeform",
      { PROPERTY(df, RigidLayers),
        PROPERTY(df, RelaxBelow),
        PROPERTY(df, MotionReach),
        PROPERTY(df, Solver),
        PROPERTY(df, Preconditioner),
        PROPERTY(df, Tolerance),
        PROPERTY(df, MaxIterations),
        PROPERTY(df, WarmStart),
        PROPERTY(df, StiffeningExponent) } },
    { "CheckMeshInvariants",
      { PROPERTY(ck, AllowMovedNodes),
        PROPERTY(ck, VolumeTolerance),
        PROPERTY(ck, PlanarPatchesMayChange) } },
  };

}

/// Calls visit(filter name, property element) for every numeric property of
/// the plugin's XML files (string properties are array names: skipped).
void ForEachXMLProperty(const std::function<void(const std::string&, vtkXMLDataElement*)>& visit)
{
  for (const char* file : { "ComputeEENEQuality", "ReconnectDPFlips", "RemoveDegenerateTets", "LocalRemesh",
         "PseudoElasticDeform", "CheckMeshInvariants" })
  {
    const std::string path = std::string(LOCALREMESH_PLUGIN_XML_DIR) + "/" + file + ".xml";
    vtkSmartPointer<vtkXMLDataElement> root =
      vtkSmartPointer<vtkXMLDataElement>::Take(vtkXMLUtilities::ReadElementFromFile(path.c_str()));
    ASSERT_NE(root, nullptr) << path;
    vtkXMLDataElement* proxy = root->LookupElementWithName("SourceProxy");
    ASSERT_NE(proxy, nullptr) << path;
    for (int i = 0; i < proxy->GetNumberOfNestedElements(); ++i)
    {
      vtkXMLDataElement* property = proxy->GetNestedElement(i);
      const std::string tag = property->GetName();
      if (tag.find("VectorProperty") != std::string::npos && tag != "StringVectorProperty" &&
        property->GetAttribute("name"))
      {
        visit(proxy->GetAttribute("name"), property);
      }
    }
  }
}
} // namespace


TEST(PropertyDefaults, XMLDefaultsAreTheFiltersAndTheCores)
{
  Stages stages;
  int compared = 0;
  ForEachXMLProperty([&](const std::string& name, vtkXMLDataElement* property) {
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
    const auto& getters = stages.Filters.at(name);
    ASSERT_TRUE(getters.count(pname)) << name << "." << pname << " is not in this test";
    EXPECT_EQ(Numbers(property->GetAttribute("default_values")), getters.at(pname).Get())
      << name << "." << pname << ": the XML default is not the filter's";
    ++compared;
  });
  EXPECT_GT(compared, 40);
}

// The GUI's slider range (IntRangeDomain, DoubleRangeDomain) is what the
// setter accepts: each end is kept, a value beyond it is clamped to it, and a
// property with no end in the XML has none in its setter either.
TEST(PropertyDefaults, XMLRangesAreTheSettersClamps)
{
  Stages stages;
  int compared = 0;
  ForEachXMLProperty([&](const std::string& name, vtkXMLDataElement* property) {
    vtkXMLDataElement* domain = property->FindNestedElementWithName("IntRangeDomain");
    domain = domain ? domain : property->FindNestedElementWithName("DoubleRangeDomain");
    const std::string pname = property->GetAttribute("name");
    const Access& access = stages.Filters.at(name).at(pname);
    if (!domain || !access.Set)
    {
      return;
    }
    const std::string what = name + "." + pname;
    const std::vector<double> min = Numbers(domain->GetAttribute("min")), max = Numbers(domain->GetAttribute("max"));
    const std::vector<double> defaults = access.Get();
    const double far = 1e9;
    for (const auto& end : { std::make_pair(min, -1.0), std::make_pair(max, 1.0) })
    {
      const double beyond = end.first.empty() ? end.second * far : end.first[0] + end.second * (1 + std::abs(end.first[0]));
      access.Set(beyond);
      const double expected = end.first.empty() ? beyond : end.first[0];
      EXPECT_EQ(access.Get(), std::vector<double>{ expected }) << what << " set to " << beyond;
      if (!end.first.empty())
      {
        access.Set(end.first[0]);
        EXPECT_EQ(access.Get(), end.first) << what << " set to its end";
      }
    }
    access.Set(defaults[0]);
    ++compared;
  });
  EXPECT_GT(compared, 30);
}
