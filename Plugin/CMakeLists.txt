paraview_add_plugin(LocalRemesh
  VERSION "${PROJECT_VERSION}"
  MODULES LocalRemesh::Filters
  MODULE_FILES "${CMAKE_CURRENT_SOURCE_DIR}/../Filters/vtk.module"
  SERVER_MANAGER_XML
    ComputeEENEQuality.xml
    ReconnectDPFlips.xml
    RemoveDegenerateTets.xml
    CheckMeshInvariants.xml
    PseudoElasticDeform.xml
    LocalRemesh.xml
  UI_RESOURCES "${CMAKE_CURRENT_SOURCE_DIR}/../Icons/LocalRemeshIcons.qrc"
  SOURCES
    LocalRemeshColorSettings.cxx)
# The colour settings hook talks to ParaView's settings singleton and names
# the types as the core does.
target_link_libraries(LocalRemesh PRIVATE ParaView::RemotingServerManager LocalRemeshCore)
