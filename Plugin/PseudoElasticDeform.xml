<ServerManagerConfiguration>
  <ProxyGroup name="filters">
    <SourceProxy name="PseudoElasticDeform" class="vtkPseudoElasticDeform" label="Pseudo-Elastic Deform">
      <Documentation
        long_help="Moves a tet mesh with its boundary: the pseudo-elastic mesh motion of Moyle and Ventikos, section 2.4, by linear elasticity with Poisson's ratio 0 and a rigid layer of elements next to moving boundaries."
        short_help="Move the mesh with prescribed boundary displacements (linear elasticity, nu = 0).">
        The displacement of every node on the boundary, on a region interface (RegionArray) or on a
        face next to a non-tet cell is prescribed by a point vector array (DisplacementArray); its
        values at the other nodes are ignored. Those are solved for by P1 linear elasticity with
        Poisson's ratio 0 (lambda = 0, element stiffness mu V [(g_i . g_j) delta_ab + g_i[b] g_j[a]]):
        the paper calls its solid model hyper-elastic; linear elasticity is what this filter does.
        As in the paper, the nodes within RigidLayers element layers of a moving boundary (prescribed
        nodes with a nonzero displacement) move exactly with it: by the patch's rigid motion when its
        displacements are rigid (a least-squares fit that reproduces them), otherwise with the
        inverse-squared-distance mean of their neighbours' in the boundary patch and the layers before
        (so the layers follow the boundary's shape), but never a node no nearer the moving boundary
        than a fixed one (half the layers between the two stay free); the deformation is then taken up further into the
        volume, where the repairs of Local Remesh act. The output is the input with the nodes moved
        (double precision; prescribed nodes land exactly on x + d), connectivity and every array
        unchanged, plus the point array MeshDisplacement and field data DeformIterations,
        DeformResidual, DeformSolver (1 CG, 2 direct, 0 nothing to solve), DeformSeconds, RigidNodes, RelaxedNodes and InvertedTets
        (before, after; tets with non-positive volume by the exact orientation test; a warning when
        the motion inverts tets). Bad input (no or not a 3-component displacement array, NaN or
        infinite prescribed values, NaN coordinates) or a solve that does not converge gives an
        error, and the input is passed through unchanged.
      </Documentation>
      <InputProperty name="Input" command="SetInputConnection">
        <ProxyGroupDomain name="groups">
          <Group name="sources" />
          <Group name="filters" />
        </ProxyGroupDomain>
        <DataTypeDomain name="input_type">
          <DataType value="vtkUnstructuredGrid" />
        </DataTypeDomain>
        <InputArrayDomain name="point_vectors" attribute_type="point" number_of_components="3" />
        <InputArrayDomain name="cell_arrays" attribute_type="cell" number_of_components="1" optional="1" />
        <Documentation>The tetrahedral mesh, with a point array of prescribed displacements (other
          cells pass through unchanged: their nodes are prescribed too).</Documentation>
      </InputProperty>
      <StringVectorProperty name="DisplacementArray" label="Displacement Array" command="SetInputArrayToProcess" number_of_elements="5"
        element_types="0 0 0 0 2" animateable="0">
        <ArrayListDomain name="array_list" attribute_type="Vectors" input_domain_name="point_vectors">
          <RequiredProperties>
            <Property name="Input" function="Input" />
          </RequiredProperties>
        </ArrayListDomain>
        <Documentation>The point array (3 components) of displacements: prescribed at the nodes on the
          boundary, region interfaces and faces next to non-tet cells; at the other nodes ignored (or,
          with WarmStart, where CG starts).</Documentation>
      </StringVectorProperty>
      <StringVectorProperty name="RegionArray" label="Region Array" command="SetRegionArray" number_of_elements="1" default_values="(none)">
        <ArrayListDomain name="array_list" input_domain_name="cell_arrays" none_string="(none)">
          <RequiredProperties>
            <Property name="Input" function="Input" />
          </RequiredProperties>
        </ArrayListDomain>
        <Documentation>Cell array of region or material ids: the nodes on faces between cells of different
          value are prescribed, like the boundary's. (none): no interfaces.</Documentation>
      </StringVectorProperty>
      <IntVectorProperty name="RigidLayers" label="Rigid Layers" command="SetRigidLayers" number_of_elements="1" default_values="2">
        <IntRangeDomain name="range" min="0" max="20" />
        <Documentation>The rigid region of section 2.4: nodes within this many element layers of a moving
          boundary (breadth-first over the mesh edges) move exactly with it, rigidly when the boundary
          patch's motion is rigid, else with the distance-weighted mean of their neighbours' in the patch and
          the layers before; never a node no nearer the moving boundary than a fixed one. 0: off.</Documentation>
      </IntVectorProperty>
      <DoubleVectorProperty name="RelaxBelow" label="Relax Below" command="SetRelaxBelow" number_of_elements="1" default_values="0.7">
        <DoubleRangeDomain name="range" min="0" max="1" />
        <Documentation>Beyond the paper: after the elastic solve, each free node outside the rigid layers at a
          tet whose EAS the motion lowered below this moves to the mean of its neighbours, where every tet at
          it stays positive, their mean EAS rises and their least does not fall (a smart Laplacian; tets the
          motion did not degrade stay as they were). Over a long back-and-forth run it keeps the quality
          the incremental motion and the repairs otherwise lose period after period; 0.7 by measurement
          (the user guide). 0: the elastic motion alone. Field data RelaxedNodes (candidates, moved).</Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="MotionReach" label="Motion Reach" command="SetMotionReach" number_of_elements="1" default_values="0">
        <DoubleRangeDomain name="range" min="0" max="10" />
        <Documentation>Beyond the paper: the elastic solve covers only the nodes within this many times the
          moving boundary's extent (the diagonal of its bounding box) of it, and holds the nodes past that
          still, as a wall would: the solve's cost follows the moving boundary instead of the domain. 0: the
          whole domain (section 2.4). What the truncation costs in quality: the user guide. Field data
          MotionReach (distance, nodes held).</Documentation>
      </DoubleVectorProperty>
      <PropertyGroup label="Motion">
        <Property name="DisplacementArray" />
        <Property name="RegionArray" />
        <Property name="RigidLayers" />
        <Property name="RelaxBelow" />
        <Property name="MotionReach" />
      </PropertyGroup>
      <IntVectorProperty name="Solver" label="Solver" command="SetSolver" number_of_elements="1" default_values="0">
        <EnumerationDomain name="enum">
          <Entry value="0" text="Automatic" />
          <Entry value="1" text="ConjugateGradient" />
          <Entry value="2" text="Direct" />
        </EnumerationDomain>
        <Documentation>Automatic: conjugate gradients with the diagonal (Jacobi) preconditioner, and the
          direct sparse LDL^T solve only below 100 free nodes (measured: the direct solve was never
          faster, and its cost grows quickly in 3D: 0.13 s against CG's 0.01 s at 1,331 free nodes).
          ConjugateGradient: always CG (Tolerance, MaxIterations, WarmStart). Direct: always the
          direct solve (exact, but time and memory grow fast with the mesh).</Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="Preconditioner" label="Preconditioner" command="SetPreconditioner" number_of_elements="1" default_values="3">
        <EnumerationDomain name="enum">
          <Entry value="3" text="Automatic" />
          <Entry value="1" text="Jacobi" />
          <Entry value="0" text="IncompleteCholesky" />
          <Entry value="2" text="AlgebraicMultigrid" />
        </EnumerationDomain>
        <Documentation>CG's preconditioner. Automatic: Jacobi up to 500,000 free nodes, hypre's BoomerAMG
          (one V-cycle) above, where its nearly constant iteration count beats Jacobi's growing one
          (measured: the user guide). Field data DeformPreconditioner.</Documentation>
      </IntVectorProperty>
      <DoubleVectorProperty name="Tolerance" label="Tolerance" command="SetTolerance" number_of_elements="1" default_values="1e-6">
        <DoubleRangeDomain name="range" min="1e-14" max="0.1" />
        <Documentation>CG stops when the relative residual |b - Ax| / |b| falls below this.</Documentation>
      </DoubleVectorProperty>
      <IntVectorProperty name="MaxIterations" label="Max Iterations" command="SetMaxIterations" number_of_elements="1" default_values="10000">
        <IntRangeDomain name="range" min="1" max="100000" />
        <Documentation>Most CG iterations; a solve that reaches this above Tolerance is an error (the
          input is passed through).</Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="WarmStart" label="Warm Start" command="SetWarmStart" number_of_elements="1" default_values="0">
        <BooleanDomain name="bool" />
        <Documentation>CG starts from the DisplacementArray's values at the free nodes (e.g. the previous
          time step's MeshDisplacement) instead of 0.</Documentation>
      </IntVectorProperty>
      <DoubleVectorProperty name="StiffeningExponent" label="Stiffening Exponent" command="SetStiffeningExponent" number_of_elements="1"
        default_values="0">
        <DoubleRangeDomain name="range" min="0" max="3" />
        <Documentation>Beyond the paper (a common choice in FSI): each element's stiffness is scaled by
          (V_mean / |V|)^chi, so small elements are stiffer and deform less. 0: off.</Documentation>
      </DoubleVectorProperty>
      <PropertyGroup label="Solver">
        <Property name="Solver" />
        <Property name="Preconditioner" />
        <Property name="Tolerance" />
        <Property name="MaxIterations" />
        <Property name="WarmStart" />
        <Property name="StiffeningExponent" />
      </PropertyGroup>
      <Hints>
        <ShowInMenu category="Local Remeshing" />
      </Hints>
    </SourceProxy>
  </ProxyGroup>
</ServerManagerConfiguration>
