<ServerManagerConfiguration>
  <ProxyGroup name="filters">
    <SourceProxy name="RemoveDegenerateTets" class="vtkRemoveDegenerateTets" label="Remove Degenerate Tets">
      <Documentation
        long_help="Removes the flat tets reconnection cannot fix by the paper's type-by-type edge split and collapse repairs (Moyle and Ventikos, sections 2.3 and 3.2)."
        short_help="Repair Type I-IV flat tets by edge split and collapse.">
        Classifies every tet as Compute EE/NE Quality does and repairs each degenerate one by the
        method of its type: Type I splits both crossing diagonals and collapses the edge between the
        two new nodes (one new node, on a diagonal); Type II moves the node of the smallest NE onto
        its edge; Type III collapses the shortest apex edge toward the basal node; Type IV collapses
        the shortest edge to its midpoint. Each repair is checked first (exact orientation, locked
        faces and nodes, fit) and made only when the minimum quality of the tets it replaces rises;
        when the type's own repair fails the others are tried, then any collapse of a free node of
        the tet, and last (beyond the paper) splitting an edge of the tet with a new node at the
        point that maximises the minimum quality around it, or else moving a free node of the tet
        along one of its edges or to the point that maximises the minimum quality of its tets.
        Inverted and flat tets are untangled first in every pass: flips, then a free node moved into
        the kernel of its star (the points where all its tets are positive), then several free nodes
        moved together, then the tangled cavity refilled from one new node. Passes repeat, with a reconnection
        pass between them, until none is left or a pass changes nothing. Boundary faces, region
        interfaces and faces next to non-tet cells never change, nor do their nodes. Point data of
        new and moved nodes is interpolated along their edge, or in the tet they were placed in; new cells inherit the cell data of the
        cell they replace. Adds NodeOrigin (0 kept, 1 created, 2 moved), OriginalPointId and
        RepairType (1-4 the repair that made the cell, 5 a node of it moved, 6 an edge split at the best point, 7 a reconnection pass, 10 a tangled cavity refilled, 0 untouched); field
        data: found, repaired and left per type and why, node changes, largest displacement, seconds.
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
      <DoubleVectorProperty name="SEThreshold" label="SE Threshold" command="SetSEThreshold" number_of_elements="1" default_values="0.2">
        <DoubleRangeDomain name="range" min="0" max="1" />
        <Documentation>Type IV: shortest edge below this fraction of the mean edge (section 3.2: 0.2).</Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="NEThreshold" label="NE Threshold" command="SetNEThreshold" number_of_elements="1" default_values="0.21">
        <DoubleRangeDomain name="range" min="0" max="1" />
        <Documentation>Type II: node-to-edge distance (Eq. 6) below this fraction of the mean edge (0.21).</Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="EASThreshold" label="EAS Threshold" command="SetEASThreshold" number_of_elements="1" default_values="0.2">
        <DoubleRangeDomain name="range" min="0" max="1" />
        <Documentation>Only tets with EAS below this are degenerate; Type III: "NF real" (a node over its opposite face) (0.2).</Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="EEThreshold" label="EE Threshold" command="SetEEThreshold" number_of_elements="1" default_values="0.18">
        <DoubleRangeDomain name="range" min="0" max="1" />
        <Documentation>Type I: crossing diagonals closer than this fraction of the mean edge (Eq. 5) (0.18).</Documentation>
      </DoubleVectorProperty>
      <PropertyGroup label="Classification thresholds">
        <Property name="SEThreshold" />
        <Property name="NEThreshold" />
        <Property name="EASThreshold" />
        <Property name="EEThreshold" />
      </PropertyGroup>
      <IntVectorProperty name="Objective" label="Objective" command="SetObjective" number_of_elements="1" default_values="0">
        <EnumerationDomain name="enum">
          <Entry value="0" text="EAS" />
          <Entry value="1" text="SF" />
          <Entry value="2" text="NSR" />
          <Entry value="3" text="Min sine of dihedral angles" />
        </EnumerationDomain>
        <Documentation>The quality whose minimum over the replaced tets a repair must raise.</Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="TypeIBreakPoint" label="Type I Break Point" command="SetTypeIBreakPoint" number_of_elements="1" default_values="0">
        <EnumerationDomain name="enum">
          <Entry value="0" text="Midpoint" />
          <Entry value="1" text="Nearest" />
        </EnumerationDomain>
        <Documentation>Where Type I breaks the crossing diagonals: at their midpoints (the paper found this
          gives the better quality most often) or at their points nearest each other. The new node ends on
          one of the diagonals at its break point, the better of the two.</Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="TryAllRepairs" label="Try All Repairs" command="SetTryAllRepairs" number_of_elements="1" default_values="0">
        <BooleanDomain name="bool" />
        <Documentation>Try every repair on each degenerate tet and make the best (as the Table 2 experiment
          did). Off: the type's own repair, then the others (I, II, IV, III) until one is made.</Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="MaxPasses" label="Max Passes" command="SetMaxPasses" number_of_elements="1" default_values="10">
        <IntRangeDomain name="range" min="1" max="100" />
        <Documentation>Most classify-and-repair passes.</Documentation>
      </IntVectorProperty>
      <DoubleVectorProperty name="PolishBelow" label="Polish Below" command="SetPolishBelow" number_of_elements="1" default_values="0">
        <DoubleRangeDomain name="range" min="0" max="1" />
        <Documentation>Beyond the paper: tets that are not degenerate but whose EAS is below this are polished in
          the same passes, after the degenerate ones, by the repairs that need no type and make no node (a collapse of a free node, or a free node moved; not tried with the neighbourhood
          reconnected), each made only when the minimum quality of the tets it replaces rises by 0.01 at
          least and no more degenerate tets are left. 0: off. Off by default: this stage is the paper's removal (Local Remesh polishes below 0.3).</Documentation>
      </DoubleVectorProperty>
      <IntVectorProperty name="FlipPlanarBoundary" label="Flip Planar Boundary" command="SetFlipPlanarBoundary" number_of_elements="1" default_values="0">
        <BooleanDomain name="bool" />
        <Documentation>Beyond the paper, off by default: the reconnections (between passes and with each repair) may also
          flip edges of planar boundary patches, where the two boundary faces at the edge lie exactly in one
          plane, belong to no non-tet cell, have tets of one region behind them and make a convex quad: the
          boundary then covers the same surface with other triangles (its nodes stay, and Check Mesh
          Invariants accepts it with Planar Patches May Change). For the degenerate tets that the locked
          triangulation holds.</Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="ReconnectEachRepair" label="Reconnect Each Repair" command="SetReconnectEachRepair" number_of_elements="1" default_values="1">
        <BooleanDomain name="bool" />
        <Documentation>When no repair of a tet raises the minimum quality of the tets it replaces, try the
          repairs again together with the reconnection of their neighbourhood (on a copy of it) and make the
          best that raises the minimum then (beyond the paper: the paper reconnects only between passes).</Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="ReconnectBetweenPasses" label="Reconnect Between Passes" command="SetReconnectBetweenPasses" number_of_elements="1" default_values="1">
        <BooleanDomain name="bool" />
        <Documentation>Run the reconnection stage (default properties) between passes, around the
          repairs of the pass (the rest of the mesh counts as reconnected already: apply Reconnect first).</Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="CompareRepairs" label="Compare Repairs" command="SetCompareRepairs" number_of_elements="1" default_values="0"
        panel_visibility="advanced">
        <BooleanDomain name="bool" />
        <Documentation>Leave the mesh as it is and add, for every tet with EAS below EASThreshold, what each
          repair would give it (the experiment of section 3.2, Table 2): RepairQualityBefore and
          RepairQualityTypeI to TypeIV, the minimum Objective over the tets the repairs touch before and after
          each (NaN where a repair cannot be made).</Documentation>
      </IntVectorProperty>
      <StringVectorProperty name="RegionArray" label="Region Array" command="SetRegionArray" number_of_elements="1" default_values="(none)">
        <ArrayListDomain name="array_list" input_domain_name="cell_arrays" none_string="(none)">
          <RequiredProperties>
            <Property name="Input" function="Input" />
          </RequiredProperties>
        </ArrayListDomain>
        <Documentation>Cell array of region or material ids: faces between cells of different value are
          interfaces and never change, nor do their nodes. (none): no interfaces.</Documentation>
      </StringVectorProperty>
      <IntVectorProperty name="SeamRings" label="Seam Rings" command="SetSeamRings" number_of_elements="1" default_values="2"
        panel_visibility="advanced">
        <IntRangeDomain name="range" min="0" max="16" />
        <Documentation>Under MPI (a partitioned mesh, one piece per rank): each rank first repairs its
          own piece, where the faces of the cut between pieces stay; then the cells within this many
          node rings of the cut are gathered on rank 0 and repaired as one mesh, so that nothing is
          left at the cut. 0: no second phase (the cut's faces stay). Serial runs ignore it.</Documentation>
      </IntVectorProperty>
      <PropertyGroup label="Repairs">
        <Property name="Objective" />
        <Property name="TypeIBreakPoint" />
        <Property name="TryAllRepairs" />
        <Property name="MaxPasses" />
        <Property name="PolishBelow" />
        <Property name="FlipPlanarBoundary" />
        <Property name="ReconnectEachRepair" />
        <Property name="ReconnectBetweenPasses" />
      </PropertyGroup>
      <PropertyGroup label="Regions and output">
        <Property name="CompareRepairs" />
        <Property name="RegionArray" />
        <Property name="SeamRings" />
      </PropertyGroup>
      <Hints>
        <ShowInMenu category="Local Remeshing" icon=":/LocalRemeshIcons/RemoveDegenerateTets.svg" />
      </Hints>
    </SourceProxy>
  </ProxyGroup>
</ServerManagerConfiguration>
