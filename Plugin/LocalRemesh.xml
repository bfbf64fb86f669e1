<ServerManagerConfiguration>
  <ProxyGroup name="filters">
    <SourceProxy name="LocalRemesh" class="vtkLocalRemesh" label="Local Remesh">
      <Documentation
        long_help="The whole local remeshing workflow of Moyle and Ventikos (section 3.1, Fig. 11), iterated: reconnection, degenerate removal and size control in one pass over a shared mesh."
        short_help="Reconnect, remove degenerate tets and keep the mesh size, iterated.">
        Reconnects the whole mesh (as Reconnect (DP Flips)), then repeats while anything changes:
        removes the degenerate tets (as Remove Degenerate Tets), keeps the mesh size (edges longer
        than SplitAbove times their target length are split at their midpoint, Fig. 4; edges shorter
        than CollapseBelow times it are collapsed toward one end, Fig. 5), and reconnects where those
        changed the mesh. Every change follows the same rules: boundary faces, region interfaces and
        faces next to non-tet cells never change, nor do their nodes; every new tet is positive by an
        exact test; the local minimum quality does not drop (a size change's new tets stay above the
        lowest of the tets they replace, or, when they leave no edge out of the band, of the tets
        around them); no change leaves more degenerate tets than it removes. The target edge length per node comes from SizeArray,
        or, without one, from the input mesh (at each node, the geometric mean of its edges' mean length and of the edge of a regular tet of its tets' mean volume), and is
        written as the point array TargetSize: pass it back as SizeArray at the next step of a loop,
        and the mesh keeps the size it was made with. Kept nodes stay bit for bit, in input order,
        then the new ones; point data of new and moved nodes is interpolated along their edge (or in
        the tet that contained them), new cells inherit from the cell they replace. Adds NodeOrigin,
        OriginalPointId, TargetSize and RepairType (1-7 as Remove Degenerate Tets, 8 a long edge
        split, 9 a short edge collapsed); field data: counts per type before and after, minimum
        quality, node changes, size changes, seconds per stage (also in the output messages).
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
        <InputArrayDomain name="point_arrays" attribute_type="point" number_of_components="1" optional="1" />
        <InputArrayDomain name="point_vectors" attribute_type="point" number_of_components="3" optional="1" />
        <Documentation>The tetrahedral mesh (other cells pass through and lock their faces).</Documentation>
      </InputProperty>

      <IntVectorProperty name="Objective" label="Objective" command="SetObjective" number_of_elements="1" default_values="0">
        <EnumerationDomain name="enum">
          <Entry value="0" text="EAS" />
          <Entry value="1" text="SF" />
          <Entry value="2" text="NSR" />
          <Entry value="3" text="Min sine of dihedral angles" />
        </EnumerationDomain>
        <Documentation>The quality every change must raise (reconnections, repairs) or keep (size changes)
          over the tets it replaces: equi-angle skewness with dihedral angles (Eq. 4, the paper's choice),
          shape factor (Eq. 1), normalised shape ratio (Eq. 2), or the smallest sine of the dihedral angles.</Documentation>
      </IntVectorProperty>
      <DoubleVectorProperty name="ThresholdSweep" label="Threshold Sweep" command="AddSweepThreshold" clean_command="ClearSweepThresholds"
        repeat_command="1" number_of_elements_per_command="1" use_index="0"
        number_of_elements="4" default_values="0.1 0.2 0.3 0.4">
        <Documentation>Rising thresholds of the reconnection sweep (section 3.1): only tets whose Objective
          is below the current threshold are inspected, until nothing improves; then the next.</Documentation>
      </DoubleVectorProperty>
      <IntVectorProperty name="MaxRingSize" label="Max Ring Size" command="SetMaxRingSize" number_of_elements="1" default_values="8">
        <IntRangeDomain name="range" min="3" max="20" />
        <Documentation>Largest number of tets around an edge that edge removal tries (the paper: up to 8).</Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="MultiFaceRemoval" label="Multi Face Removal" command="SetMultiFaceRemoval" number_of_elements="1" default_values="1">
        <BooleanDomain name="bool" />
        <Documentation>Also use Shewchuk's multi-face removal (2-3 flips and beyond). Off: edge removal only,
          as in the paper.</Documentation>
      </IntVectorProperty>
      <DoubleVectorProperty name="MinimumImprovement" label="Minimum Improvement" command="SetMinimumImprovement" number_of_elements="1" default_values="0">
        <DoubleRangeDomain name="range" min="0" max="1" />
        <Documentation>A reconnection must raise the local minimum quality by more than this (section 3.1
          discusses 0.2).</Documentation>
      </DoubleVectorProperty>
      <PropertyGroup label="Reconnection">
        <Property name="Objective" />
        <Property name="ThresholdSweep" />
        <Property name="MaxRingSize" />
        <Property name="MultiFaceRemoval" />
        <Property name="MinimumImprovement" />
      </PropertyGroup>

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
        <Documentation>Only tets with EAS below this are degenerate; Type III: "NF real" (0.2).</Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="EEThreshold" label="EE Threshold" command="SetEEThreshold" number_of_elements="1" default_values="0.18">
        <DoubleRangeDomain name="range" min="0" max="1" />
        <Documentation>Type I: crossing diagonals closer than this fraction of the mean edge (Eq. 5) (0.18).</Documentation>
      </DoubleVectorProperty>
      <IntVectorProperty name="TypeIBreakPoint" label="Type I Break Point" command="SetTypeIBreakPoint" number_of_elements="1" default_values="0">
        <EnumerationDomain name="enum">
          <Entry value="0" text="Midpoint" />
          <Entry value="1" text="Nearest" />
        </EnumerationDomain>
        <Documentation>Where Type I breaks the crossing diagonals: midpoints (the paper's finding) or the
          points nearest each other.</Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="TryAllRepairs" label="Try All Repairs" command="SetTryAllRepairs" number_of_elements="1" default_values="0">
        <BooleanDomain name="bool" />
        <Documentation>Try every repair on each degenerate tet and make the best. Off: the type's own
          repair, then the others (I, II, IV, III) until one is made.</Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="MaxPasses" label="Max Passes" command="SetMaxPasses" number_of_elements="1" default_values="10">
        <IntRangeDomain name="range" min="1" max="100" />
        <Documentation>Most classify-and-repair passes of each removal.</Documentation>
      </IntVectorProperty>
      <DoubleVectorProperty name="PolishBelow" label="Polish Below" command="SetPolishBelow" number_of_elements="1" default_values="0.3">
        <DoubleRangeDomain name="range" min="0" max="1" />
        <Documentation>Beyond the paper: tets that are not degenerate but whose EAS is below this are polished, by the repairs that need no type and make no node (a collapse of a free node, or a free node moved; not tried with the
          neighbourhood reconnected), each made only when the minimum quality of the tets it replaces rises
          by 0.01 at least and no more degenerate tets are left: in one removal of at most 2 passes after
          the rounds, and a reconnection around it. 0: off (the paper's loop). 0.3 (about 21 degrees) by
          measurement on the moving sphere against mmg3d -optim (the user guide).</Documentation>
      </DoubleVectorProperty>
      <IntVectorProperty name="FlipPlanarBoundary" label="Flip Planar Boundary" command="SetFlipPlanarBoundary" number_of_elements="1" default_values="0">
        <BooleanDomain name="bool" />
        <Documentation>Beyond the paper, off by default: the reconnections (between passes and with each repair, the sweeps and the size control's) may also
          flip edges of planar boundary patches, where the two boundary faces at the edge lie exactly in one
          plane, belong to no non-tet cell, have tets of one region behind them and make a convex quad: the
          boundary then covers the same surface with other triangles (its nodes stay, and Check Mesh
          Invariants accepts it with Planar Patches May Change). For the degenerate tets that the locked
          triangulation holds.</Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="ReconnectBetweenPasses" label="Reconnect Between Passes" command="SetReconnectBetweenPasses" number_of_elements="1" default_values="1">
        <BooleanDomain name="bool" />
        <Documentation>Reconnect around each removal pass's repairs before the next pass.</Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="ReconnectEachRepair" label="Reconnect Each Repair" command="SetReconnectEachRepair" number_of_elements="1" default_values="1">
        <BooleanDomain name="bool" />
        <Documentation>When no repair of a tet raises the minimum quality alone, try the repairs together with
          the reconnection of their neighbourhood (beyond the paper).</Documentation>
      </IntVectorProperty>
      <PropertyGroup label="Degenerate removal">
        <Property name="SEThreshold" />
        <Property name="NEThreshold" />
        <Property name="EASThreshold" />
        <Property name="EEThreshold" />
        <Property name="TypeIBreakPoint" />
        <Property name="TryAllRepairs" />
        <Property name="MaxPasses" />
        <Property name="PolishBelow" />
        <Property name="FlipPlanarBoundary" />
        <Property name="ReconnectBetweenPasses" />
        <Property name="ReconnectEachRepair" />
      </PropertyGroup>

      <IntVectorProperty name="KeepSize" label="Keep Size" command="SetKeepSize" number_of_elements="1" default_values="1">
        <BooleanDomain name="bool" />
        <Documentation>Split long and collapse short edges against the target edge length, so that over the
          steps of a loop the mesh neither coarsens (collapses remove nodes) nor stretches.</Documentation>
      </IntVectorProperty>
      <StringVectorProperty name="SizeArray" label="Size Array" command="SetSizeArray" number_of_elements="1" default_values="(none)">
        <ArrayListDomain name="array_list" input_domain_name="point_arrays" none_string="(none)">
          <RequiredProperties>
            <Property name="Input" function="Input" />
          </RequiredProperties>
        </ArrayListDomain>
        <Documentation>Point array of target edge lengths. (none): the input's TargetSize when it has one
          (the previous step's output does, so a loop keeps its size without wiring it back), otherwise
          computed from the input mesh (at each node, the geometric mean of its edges' mean length and of the edge of a regular tet of its tets' mean volume).</Documentation>
      </StringVectorProperty>
      <IntVectorProperty name="SizeFromMesh" label="Size From Mesh" command="SetSizeFromMesh" number_of_elements="1" default_values="0" panel_visibility="advanced">
        <BooleanDomain name="bool" />
        <Documentation>With SizeArray (none), compute the target edge lengths from the input mesh even when it
          carries TargetSize (a new target for a mesh that was remeshed or refined elsewhere).</Documentation>
      </IntVectorProperty>
      <DoubleVectorProperty name="SplitAbove" label="Split Above" command="SetSplitAbove" number_of_elements="1" default_values="1.7">
        <DoubleRangeDomain name="range" min="1" max="10" />
        <Documentation>Split an edge longer than this multiple of its target length (the mean of its ends'
          targets), at its midpoint. At least twice CollapseBelow. The default band, 1.7 / 0.62, keeps the node count
          of the oscillating sphere within 4% over 10 periods and of the one-way loop within 1.3% over 8
          steps (1.5 / 0.5: +24%; 1.8 / 0.7: -8%; the user guide).</Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="CollapseBelow" label="Collapse Below" command="SetCollapseBelow" number_of_elements="1" default_values="0.62">
        <DoubleRangeDomain name="range" min="0" max="1" />
        <Documentation>Collapse an edge shorter than this multiple of its target length toward one of its ends,
          which stays where it is (a locked end always stays).</Documentation>
      </DoubleVectorProperty>
      <IntVectorProperty name="PlaceNewNodes" label="Place New Nodes" command="SetPlaceNewNodes" number_of_elements="1" default_values="0" panel_visibility="advanced">
        <BooleanDomain name="bool" />
        <Documentation>Beyond the paper, whose new nodes sit at edge midpoints: a split that would lower the
          local minimum quality at the midpoint places its new node within its star where its tets' smallest
          quality is largest, before any try with reconnection. Existing nodes never move. Off by default: on
          the moving sphere it cost 1.2-1.7x the step's time and 2% more nodes after 8 steps, for worst angles
          as often lower as higher (the user guide).</Documentation>
      </IntVectorProperty>
      <PropertyGroup label="Mesh size">
        <Property name="KeepSize" />
        <Property name="SizeArray" />
        <Property name="SizeFromMesh" />
        <Property name="SplitAbove" />
        <Property name="CollapseBelow" />
        <Property name="PlaceNewNodes" />
      </PropertyGroup>

      <IntVectorProperty name="MaxIterations" label="Max Iterations" command="SetMaxIterations" number_of_elements="1" default_values="5">
        <IntRangeDomain name="range" min="1" max="20" />
        <Documentation>Most rounds of removal, size control and reconnection after the first reconnection;
          the rounds stop as soon as one changes nothing.</Documentation>
      </IntVectorProperty>
      <StringVectorProperty name="DisplacementArray" label="Displacement Array" command="SetDisplacementArray" number_of_elements="1" default_values="(none)">
        <ArrayListDomain name="array_list" input_domain_name="point_vectors" none_string="(none)">
          <RequiredProperties>
            <Property name="Input" function="Input" />
          </RequiredProperties>
        </ArrayListDomain>
        <Documentation>The motion inside the step: a point array (3 components) of displacements, prescribed
          at the nodes on the boundary, region interfaces and faces next to non-tet cells (as Pseudo-Elastic
          Deform's DisplacementArray; the other nodes' values are ignored). The step's motion is applied in
          Substeps parts, each the pseudo-elastic motion of Pseudo-Elastic Deform (RigidLayers, its solver's
          defaults) and then the remeshing, so a large step never moves the mesh further than it can go
          without inverting tets. Moved nodes are NodeOrigin 2; the prescribed nodes end exactly at x + d.
          Adds the field data of Pseudo-Elastic Deform (DeformIterations summed, DeformResidual, DeformSolver,
          RigidNodes, DeformSeconds) and Substeps (parts, tets the moves inverted before the remeshing).
          One process only (under MPI: Pseudo-Elastic Deform, then Local Remesh). (none): the input is
          the moved mesh.</Documentation>
      </StringVectorProperty>
      <IntVectorProperty name="Substeps" label="Substeps" command="SetSubsteps" number_of_elements="1" default_values="0">
        <IntRangeDomain name="range" min="0" max="16" />
        <Documentation>With DisplacementArray: the parts of the step's motion. 0 (automatic): the rest of the
          step is solved for, and the part taken is the largest of all, 1/2, 1/4 ... of it (in sixteenths of
          the step) whose motion inverts no tet, then remeshed; k: k equal parts.</Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="RigidLayers" label="Rigid Layers" command="SetRigidLayers" number_of_elements="1" default_values="2">
        <IntRangeDomain name="range" min="0" max="20" />
        <Documentation>With DisplacementArray: Pseudo-Elastic Deform's RigidLayers (element layers that move
          with each moving boundary; 0: off).</Documentation>
      </IntVectorProperty>
      <DoubleVectorProperty name="RelaxBelow" label="Relax Below" command="SetRelaxBelow" number_of_elements="1" default_values="0.7">
        <DoubleRangeDomain name="range" min="0" max="1" />
        <Documentation>With DisplacementArray: Pseudo-Elastic Deform's RelaxBelow (the relaxation of the free
          nodes at tets the motion degraded; 0: off).</Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="MotionReach" label="Motion Reach" command="SetMotionReach" number_of_elements="1" default_values="0">
        <DoubleRangeDomain name="range" min="0" max="10" />
        <Documentation>With DisplacementArray: Pseudo-Elastic Deform's MotionReach (the solve within this many
          times the moving boundary's extent of it; 0: the whole domain).</Documentation>
      </DoubleVectorProperty>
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
      <PropertyGroup label="Loop and regions">
        <Property name="MaxIterations" />
        <Property name="RegionArray" />
        <Property name="SeamRings" />
      </PropertyGroup>
      <PropertyGroup label="Motion">
        <Property name="DisplacementArray" />
        <Property name="Substeps" />
        <Property name="RigidLayers" />
        <Property name="RelaxBelow" />
        <Property name="MotionReach" />
      </PropertyGroup>
      <Hints>
        <ShowInMenu category="Local Remeshing" icon=":/LocalRemeshIcons/LocalRemesh.svg" />
      </Hints>
    </SourceProxy>
  </ProxyGroup>
</ServerManagerConfiguration>
