# The properties several filters share are written once, in Properties/<Group>.xml,
# and each filter's XML names a group where it has it (@LOCALREMESH_<GROUP>_PROPERTIES@):
# the server-manager XMLs are made here from Plugin/<Filter>.xml.in (in the build's Plugin/).
file(GLOB property_groups CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/Properties/*.xml")
foreach(group_file IN LISTS property_groups)
  get_filename_component(group "${group_file}" NAME_WE)
  string(TOUPPER "${group}" group)
  file(READ "${group_file}" text)
  string(REGEX REPLACE "\n$" "" LOCALREMESH_${group}_PROPERTIES "${text}")
  set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS "${group_file}")
endforeach()
set(server_manager_xml)
foreach(filter ComputeEENEQuality ReconnectDPFlips RemoveDegenerateTets CheckMeshInvariants PseudoElasticDeform LocalRemesh)
  configure_file("${filter}.xml.in" "${CMAKE_CURRENT_BINARY_DIR}/${filter}.xml" @ONLY)
  list(APPEND server_manager_xml "${CMAKE_CURRENT_BINARY_DIR}/${filter}.xml")
endforeach()

paraview_add_plugin(LocalRemesh
  VERSION "${PROJECT_VERSION}"
  MODULES LocalRemesh::Filters
  MODULE_FILES "${CMAKE_CURRENT_SOURCE_DIR}/../Filters/vtk.module"
  SERVER_MANAGER_XML
    ${server_manager_xml}
  UI_RESOURCES "${CMAKE_CURRENT_SOURCE_DIR}/../Icons/LocalRemeshIcons.qrc"
  SOURCES
    LocalRemeshColorSettings.cxx)
# The colour settings hook talks to ParaView's settings singleton and names
# the types as the core does.
target_link_libraries(LocalRemesh PRIVATE ParaView::RemotingServerManager LocalRemeshCore)
