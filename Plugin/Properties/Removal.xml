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
      <IntVectorProperty name="FlipPlanarBoundary" label="Flip Planar Boundary" command="SetFlipPlanarBoundary" number_of_elements="1" default_values="0">
        <BooleanDomain name="bool" />
        <Documentation>Beyond the paper, off by default: the reconnections (between passes and with each repair) may also
          flip edges of planar boundary patches, where the two boundary faces at the edge lie exactly in one
          plane, belong to no non-tet cell, have tets of one region behind them and make a convex quad; and
          the last resorts may split such an edge at its midpoint when that lies exactly on it, the new node
          staying on the wall: the boundary then covers the same surface with other triangles (its nodes
          stay, and Check Mesh Invariants accepts it with Planar Patches May Change). For the degenerate
          tets that the locked triangulation holds.</Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="ReconnectBetweenPasses" label="Reconnect Between Passes" command="SetReconnectBetweenPasses" number_of_elements="1" default_values="1">
        <BooleanDomain name="bool" />
        <Documentation>Run the reconnection stage (default properties) between passes, around the
          repairs of the pass (the rest of the mesh counts as reconnected already: apply Reconnect first).</Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="ReconnectEachRepair" label="Reconnect Each Repair" command="SetReconnectEachRepair" number_of_elements="1" default_values="1">
        <BooleanDomain name="bool" />
        <Documentation>When no repair of a tet raises the minimum quality of the tets it replaces, try the
          repairs again together with the reconnection of their neighbourhood (on a copy of it) and make the
          best that raises the minimum then (beyond the paper: the paper reconnects only between passes).</Documentation>
      </IntVectorProperty>
