set(classes
  vtkLocalRemeshStage
  vtkComputeEENEQuality
  vtkCheckMeshInvariants
  vtkReconnectDPFlips
  vtkRemoveDegenerateTets
  vtkPseudoElasticDeform
  vtkLocalRemesh)

vtk_module_add_module(LocalRemesh::Filters
  FORCE_STATIC
  CLASSES ${classes}
  SOURCES vtkLocalRemeshConversion.cxx vtkLocalRemeshFieldData.cxx vtkLocalRemeshSeams.cxx
  HEADERS vtkLocalRemeshProperties.h
  PRIVATE_HEADERS vtkLocalRemeshConversion.h vtkLocalRemeshFieldData.h vtkLocalRemeshOptions.h vtkLocalRemeshSeams.h)
vtk_module_link(LocalRemesh::Filters PRIVATE LocalRemeshCore)
# the same warnings as the core
vtk_module_compile_options(LocalRemesh::Filters PRIVATE -Wall -Wextra)
