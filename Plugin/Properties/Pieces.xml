      <IntVectorProperty name="SeamRings" label="Seam Rings" command="SetSeamRings" number_of_elements="1" default_values="2"
        panel_visibility="advanced">
        <IntRangeDomain name="range" min="0" max="16" />
        <Documentation>Under MPI (a partitioned mesh, one piece per rank): each rank first repairs its
          own piece, where the faces of the cut between pieces stay; then the cells within this many
          node rings of the cut are gathered on rank 0 and repaired as one mesh, so that nothing is
          left at the cut. 0: no second phase (the cut's faces stay). Serial runs ignore it.</Documentation>
      </IntVectorProperty>
