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
