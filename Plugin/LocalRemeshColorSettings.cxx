// Makes ParaView show the DegenerateType array as named categories with fixed
// colours, with no colour-map editing by the user. ParaView applies the
// settings under "array_lookup_tables.<array name>" to the lookup table it
// creates for an array of that name (keys are the XML names of PVLookupTable's
// properties: IndexedLookup is Python's InterpretValuesAsCategories). The
// plugin adds them when its library is loaded, in the GUI, pvpython and pvbatch
// alike, at a priority below site and user settings so a user's choice wins.
#include "vtkSMSettings.h"

#include "Quality/DegenerateClassification.h"

#include <string>

namespace
{
// One colour per type, NotATet to Inverted (RGB).
const char* const kTypeColors[localremesh::kNumberOfDegenerateTypes] = { "0.55, 0.55, 0.55",
  "0.80, 0.84, 0.88", "0.12, 0.47, 0.71", "1.00, 0.50, 0.05", "0.17, 0.63, 0.17", "0.58, 0.40, 0.74",
  "0.84, 0.15, 0.16" };

std::string DegenerateTypeColors()
{
  std::string annotations, colors, opacities;
  for (int i = 0; i < localremesh::kNumberOfDegenerateTypes; ++i)
  {
    const int type = localremesh::NotATet + i;
    const char* separator = i ? ", " : "";
    annotations += separator + ("\"" + std::to_string(type) + "\", \"") + localremesh::DegenerateTypeName(type) + "\"";
    colors += separator + std::string(kTypeColors[i]);
    opacities += separator + std::string("1");
  }
  return R"json({ "array_lookup_tables": { "DegenerateType": { "PVLookupTable": {
    "IndexedLookup": 1, "AnnotationsInitialized": 1, "Annotations": [)json" +
    annotations + "], \"IndexedColors\": [" + colors + "], \"IndexedOpacities\": [" + opacities + "] } } } }";
}

struct RegisterDegenerateTypeColors
{
  RegisterDegenerateTypeColors()
  {
    if (vtkSMSettings* settings = vtkSMSettings::GetInstance())
    {
      settings->AddCollectionFromString(DegenerateTypeColors(), 0.5);
    }
  }
};
const RegisterDegenerateTypeColors registerOnLoad;
}
