// Makes ParaView show the DegenerateType array as named categories with fixed
// colours, with no colour-map editing by the user. ParaView applies the
// settings under "array_lookup_tables.<array name>" to the lookup table it
// creates for an array of that name (keys are the XML names of PVLookupTable's
// properties: IndexedLookup is Python's InterpretValuesAsCategories). The
// plugin adds them when its library is loaded, in the GUI, pvpython and pvbatch
// alike, at a priority below site and user settings so a user's choice wins.
#include "vtkSMSettings.h"

namespace
{
const char* const kDegenerateTypeColors = R"json(
{
  "array_lookup_tables": {
    "DegenerateType": {
      "PVLookupTable": {
        "IndexedLookup": 1,
        "AnnotationsInitialized": 1,
        "Annotations": [
          "-1", "Not a tet", "0", "Fine", "1", "Type I", "2", "Type II",
          "3", "Type III", "4", "Type IV", "5", "Inverted"
        ],
        "IndexedColors": [
          0.55, 0.55, 0.55,
          0.80, 0.84, 0.88,
          0.12, 0.47, 0.71,
          1.00, 0.50, 0.05,
          0.17, 0.63, 0.17,
          0.58, 0.40, 0.74,
          0.84, 0.15, 0.16
        ],
        "IndexedOpacities": [1, 1, 1, 1, 1, 1, 1]
      }
    }
  }
}
)json";

struct RegisterDegenerateTypeColors
{
  RegisterDegenerateTypeColors()
  {
    if (vtkSMSettings* settings = vtkSMSettings::GetInstance())
    {
      settings->AddCollectionFromString(kDegenerateTypeColors, 0.5);
    }
  }
};
const RegisterDegenerateTypeColors registerOnLoad;
}
