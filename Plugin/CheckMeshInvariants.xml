<ServerManagerConfiguration>
  <ProxyGroup name="filters">
    <SourceProxy name="CheckMeshInvariants" class="vtkCheckMeshInvariants" label="Check Mesh Invariants">
      <Documentation
        long_help="Compares a stage's input and output and reports every rule the stage broke."
        short_help="Check that a remeshing stage kept the mesh's invariants.">
        Input is the mesh before a stage, Result the mesh after it. Checked: conforming tets; no
        tet inverted or flat (exact orientation test) that was not so before; total volume kept
        (relative VolumeTolerance); boundary, region-interface and non-tet-cell faces identical, their
        corners bit for bit; kept nodes not moved (unless AllowMovedNodes); every input point and cell
        array present. The output is Result with field data InvariantsPassed (1 or 0),
        InvariantViolations (one line each), NodeChanges (kept, moved, created, deleted), Volume and
        InvertedTets (before, after). Violations are also shown as a warning.
      </Documentation>
      <InputProperty name="Input" port_index="0" command="SetInputConnection">
        <ProxyGroupDomain name="groups">
          <Group name="sources" />
          <Group name="filters" />
        </ProxyGroupDomain>
        <DataTypeDomain name="input_type">
          <DataType value="vtkUnstructuredGrid" />
        </DataTypeDomain>
        <InputArrayDomain name="cell_arrays" attribute_type="cell" number_of_components="1" optional="1" />
        <Documentation>The mesh before the stage.</Documentation>
      </InputProperty>
      <InputProperty name="Result" port_index="1" command="SetInputConnection">
        <ProxyGroupDomain name="groups">
          <Group name="sources" />
          <Group name="filters" />
        </ProxyGroupDomain>
        <DataTypeDomain name="input_type">
          <DataType value="vtkUnstructuredGrid" />
        </DataTypeDomain>
        <Documentation>The mesh after the stage.</Documentation>
      </InputProperty>
      <StringVectorProperty name="RegionArray" label="Region Array" command="SetRegionArray" number_of_elements="1" default_values="(none)">
        <ArrayListDomain name="array_list" input_domain_name="cell_arrays" none_string="(none)">
          <RequiredProperties>
            <Property name="Input" function="Input" />
          </RequiredProperties>
        </ArrayListDomain>
        <Documentation>Cell array of region ids whose interfaces must stay; (none) for none.</Documentation>
      </StringVectorProperty>
      <StringVectorProperty name="OriginalPointIdArray" label="Original Point Id Array" command="SetOriginalPointIdArray" number_of_elements="1" default_values="OriginalPointId">
        <Documentation>Point array of Result naming the input node each node is (-1 for a new node).
          Without it, node i of Result is node i of Input.</Documentation>
      </StringVectorProperty>
      <IntVectorProperty name="AllowMovedNodes" label="Allow Moved Nodes" command="SetAllowMovedNodes" number_of_elements="1" default_values="0">
        <BooleanDomain name="bool" />
        <Documentation>Kept nodes may move (the Type I, II and IV repairs move nodes; reconnection
          never does).</Documentation>
      </IntVectorProperty>
      <DoubleVectorProperty name="VolumeTolerance" label="Volume Tolerance" command="SetVolumeTolerance" number_of_elements="1" default_values="1e-12">
        <Documentation>Largest allowed relative change of the total volume.</Documentation>
        <DoubleRangeDomain name="range" min="0" max="1" />
      </DoubleVectorProperty>
      <IntVectorProperty name="PlanarPatchesMayChange" label="Planar Patches May Change" command="SetPlanarPatchesMayChange" number_of_elements="1" default_values="0">
        <BooleanDomain name="bool" />
        <Documentation>Boundary faces may differ where those of each side lie exactly in one plane, with the
          same region and facing the same way, and cover the same part of it (the same outline, bit for
          bit): a stage's Flip Planar Boundary.</Documentation>
      </IntVectorProperty>
      <PropertyGroup label="Comparison">
        <Property name="RegionArray" />
        <Property name="OriginalPointIdArray" />
        <Property name="AllowMovedNodes" />
        <Property name="VolumeTolerance" />
        <Property name="PlanarPatchesMayChange" />
      </PropertyGroup>
      <Hints>
        <ShowInMenu category="Local Remeshing" icon=":/LocalRemeshIcons/CheckMeshInvariants.svg" />
      </Hints>
    </SourceProxy>
  </ProxyGroup>
</ServerManagerConfiguration>
