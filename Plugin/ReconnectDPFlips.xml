<ServerManagerConfiguration>
  <ProxyGroup name="filters">
    <SourceProxy name="ReconnectDPFlips" class="vtkReconnectDPFlips" label="Reconnect (DP Flips)">
      <Documentation
        long_help="Topological improvement without moving a node: Shewchuk's edge removal and multi-face removal (Moyle and Ventikos, sections 2.2 and 3.1)."
        short_help="Improve connectivity by dynamic-programming flips; no node moves.">
        Sweeps the tets whose quality (Objective) is below each threshold of ThresholdSweep and
        replaces their neighbourhoods by better connectivity: edge removal (the ring of m tets around
        an interior edge becomes the 2m-4 tets over the best triangulation of its link polygon, found
        by dynamic programming; a sequence of 2-3 flips ending in a 3-2 flip) and multi-face removal
        (faces sandwiched between two nodes are removed and the tets around the new edge take their
        place; the 2-3 flip is its smallest case). A change is made only where the local minimum
        quality rises. Boundary faces, region interfaces and faces next to non-tet cells never change;
        the points are the input's, bit for bit. New tets take the cell data of the old tet that
        contains their centroid. Field data: flips by ring size and face count, tets below each
        threshold before and after, objective before and after, seconds.
      </Documentation>
      <InputProperty name="Input" command="SetInputConnection">
        <ProxyGroupDomain name="groups">
          <Group name="sources" />
          <Group name="filters" />
        </ProxyGroupDomain>
        <DataTypeDomain name="input_type">
          <DataType value="vtkUnstructuredGrid" />
        </DataTypeDomain>
        <InputArrayDomain name="cell_arrays" attribute_type="cell" number_of_components="1" optional="1" />
        <Documentation>The tetrahedral mesh (other cells pass through and lock their faces).</Documentation>
      </InputProperty>
      <IntVectorProperty name="Objective" label="Objective" command="SetObjective" number_of_elements="1" default_values="0">
        <EnumerationDomain name="enum">
          <Entry value="0" text="EAS" />
          <Entry value="1" text="SF" />
          <Entry value="2" text="NSR" />
          <Entry value="3" text="Min sine of dihedral angles" />
        </EnumerationDomain>
        <Documentation>The quality whose local minimum each change must raise: equi-angle skewness
          with dihedral angles (Eq. 4, the paper's choice, section 3.1), shape factor (Eq. 1), normalised
          shape ratio (Eq. 2), or the smallest sine of the six dihedral angles.</Documentation>
      </IntVectorProperty>
      <DoubleVectorProperty name="ThresholdSweep" label="Threshold Sweep" command="AddSweepThreshold" clean_command="ClearSweepThresholds"
        repeat_command="1" number_of_elements_per_command="1" use_index="0"
        number_of_elements="4" default_values="0.1 0.2 0.3 0.4">
        <Documentation>Rising thresholds of the sweep (section 3.1): only tets whose Objective is below the
          current threshold are inspected, until nothing improves; then the next threshold.</Documentation>
      </DoubleVectorProperty>
      <IntVectorProperty name="MaxRingSize" label="Max Ring Size" command="SetMaxRingSize" number_of_elements="1" default_values="8">
        <IntRangeDomain name="range" min="3" max="20" />
        <Documentation>Largest number of tets around an edge that edge removal tries (the paper tested
          up to 8, section 3.1; improvements came mostly from rings of 3 and 4).</Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="MultiFaceRemoval" label="Multi Face Removal" command="SetMultiFaceRemoval" number_of_elements="1" default_values="1">
        <BooleanDomain name="bool" />
        <Documentation>Also use Shewchuk's multi-face removal (the second algorithm of the manuscript the
          paper cites, section 2.2), including single 2-3 flips. Off: edge removal only, as in the paper.</Documentation>
      </IntVectorProperty>
      <DoubleVectorProperty name="MinimumImprovement" label="Minimum Improvement" command="SetMinimumImprovement" number_of_elements="1" default_values="0">
        <DoubleRangeDomain name="range" min="0" max="1" />
        <Documentation>A change must raise the local minimum quality by more than this (section 3.1
          discusses 0.2 for EAS, which halves the number of reconnections).</Documentation>
      </DoubleVectorProperty>
      <StringVectorProperty name="RegionArray" label="Region Array" command="SetRegionArray" number_of_elements="1" default_values="(none)">
        <ArrayListDomain name="array_list" input_domain_name="cell_arrays" none_string="(none)">
          <RequiredProperties>
            <Property name="Input" function="Input" />
          </RequiredProperties>
        </ArrayListDomain>
        <Documentation>Cell array of region or material ids: faces between cells of different value are
          interfaces and never change (section 2.2). (none): no interfaces.</Documentation>
      </StringVectorProperty>
      <IntVectorProperty name="RecordChanges" label="Record Changes" command="SetRecordChanges" number_of_elements="1"
        default_values="0" panel_visibility="advanced">
        <BooleanDomain name="bool" />
        <Documentation>Also record every change made, in the order made, as field data arrays:
          ChangeOperation (0 edge removal, 1 multi-face removal), ChangeSize (ring size m of an edge
          removal, face count k of a multi-face removal), ChangeQualityBefore and ChangeQualityAfter
          (the minimum Objective over the tets the change replaced and over those it made; -1 stands
          for an inverted or flat tet). The data of the paper's Fig. 10 (quality gain by ring size).</Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="SeamRings" label="Seam Rings" command="SetSeamRings" number_of_elements="1" default_values="2"
        panel_visibility="advanced">
        <IntRangeDomain name="range" min="0" max="16" />
        <Documentation>Under MPI (a partitioned mesh, one piece per rank): each rank first repairs its
          own piece, where the faces of the cut between pieces stay; then the cells within this many
          node rings of the cut are gathered on rank 0 and repaired as one mesh, so that nothing is
          left at the cut. 0: no second phase (the cut's faces stay). Serial runs ignore it.</Documentation>
      </IntVectorProperty>
      <PropertyGroup label="Reconnection">
        <Property name="Objective" />
        <Property name="ThresholdSweep" />
        <Property name="MaxRingSize" />
        <Property name="MultiFaceRemoval" />
        <Property name="MinimumImprovement" />
      </PropertyGroup>
      <PropertyGroup label="Regions and output">
        <Property name="RegionArray" />
        <Property name="RecordChanges" />
        <Property name="SeamRings" />
      </PropertyGroup>
      <Hints>
        <ShowInMenu category="Local Remeshing" icon=":/LocalRemeshIcons/ReconnectDPFlips.svg" />
      </Hints>
    </SourceProxy>
  </ProxyGroup>
</ServerManagerConfiguration>
