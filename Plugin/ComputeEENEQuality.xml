<ServerManagerConfiguration>
  <ProxyGroup name="filters">
    <SourceProxy name="ComputeEENEQuality" class="vtkComputeEENEQuality" label="Compute EE/NE Quality">
      <Documentation
        long_help="Tetrahedron quality measures and the Type I-IV classification of flat tets (Moyle and Ventikos, sections 2.1 and 2.3)."
        short_help="Quality measures and degenerate-tet classification.">
        Writes per cell: SF (Eq. 1, signed shape factor), NSR (Eq. 2, 3r/R),
        QS (Eq. 3 as printed, V / sum of squared edges, a length),
        QSNormalized (V / l_rms^3 scaled to 1 for the regular tet),
        EAS (Eq. 4 with dihedral angles: 1 regular, 0 flat), MinDihedralAngle and
        MaxDihedralAngle (degrees), EE (Eq. 5, closest distance of opposite edges),
        NE (Eq. 6, smallest node-to-edge distance within a face), SE (shortest edge),
        NF (smallest node-to-opposite-face distance), the last four divided by the
        tet's mean edge length; NFReal (1 when that node projects inside its face);
        and DegenerateType: 0 Fine, 1-4 Type I-IV, 5 Inverted (exact orientation
        test, V &lt;= 0), -1 not a tetrahedron. Priority IV, II, III, I (section 2.3).
        Field data: DegenerateTypeCounts and, per measure, Minimum/Mean/Maximum/Count.
      </Documentation>
      <InputProperty name="Input" command="SetInputConnection">
        <ProxyGroupDomain name="groups">
          <Group name="sources" />
          <Group name="filters" />
        </ProxyGroupDomain>
        <DataTypeDomain name="input_type">
          <DataType value="vtkUnstructuredGrid" />
        </DataTypeDomain>
        <Documentation>The tetrahedral mesh (other cells pass through as "Not a tet").</Documentation>
      </InputProperty>
      <DoubleVectorProperty name="SEThreshold" label="SE Threshold" command="SetSEThreshold" number_of_elements="1" default_values="0.2">
        <DoubleRangeDomain name="range" min="0" max="1" />
        <Documentation>Type IV (section 2.3, threshold from section 3.2): the shortest edge is below this
          fraction of the tet's mean edge length. Checked first.</Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="NEThreshold" label="NE Threshold" command="SetNEThreshold" number_of_elements="1" default_values="0.21">
        <DoubleRangeDomain name="range" min="0" max="1" />
        <Documentation>Type II (section 2.3, threshold from section 3.2): a node lies closer to an edge of
          one of its faces (NE, Eq. 6) than this fraction of the mean edge length. Checked second.</Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="EASThreshold" label="EAS Threshold" command="SetEASThreshold" number_of_elements="1" default_values="0.2">
        <DoubleRangeDomain name="range" min="0" max="1" />
        <Documentation>Degenerate at all (section 3.2): only tets with equi-angle skewness (Eq. 4) below
          this value are classified. Type III (section 2.3) is then a tet whose node nearest its
          opposite face projects inside that face ("NF real", triangular footprint), checked third.</Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="EEThreshold" label="EE Threshold" command="SetEEThreshold" number_of_elements="1" default_values="0.18">
        <DoubleRangeDomain name="range" min="0" max="1" />
        <Documentation>Type I (section 2.3, threshold from section 3.2): two opposite edges cross, i.e. their
          closest points lie inside both (quadrilateral footprint), closer than this fraction of the
          mean edge length (EE, Eq. 5). Checked last.</Documentation>
      </DoubleVectorProperty>
      <IntVectorProperty name="CheckConformity" label="Check Conformity" command="SetCheckConformity"
        number_of_elements="1" default_values="1" panel_visibility="advanced">
        <BooleanDomain name="bool" />
        <Documentation>Warn when the tetrahedra do not form a conforming mesh (a face shared by three or more
          tets, a tet with a repeated node): the quality is computed anyway, but the other stages refuse such
          input. Off saves matching every face (about a third of this filter's time) where the input is known
          to be a mesh, such as another stage's output in a loop.</Documentation>
      </IntVectorProperty>
      <PropertyGroup label="Classification thresholds (fractions of the mean edge length)">
        <Property name="SEThreshold" />
        <Property name="NEThreshold" />
        <Property name="EASThreshold" />
        <Property name="EEThreshold" />
      </PropertyGroup>
      <Hints>
        <ShowInMenu category="Local Remeshing" icon=":/LocalRemeshIcons/ComputeEENEQuality.svg" />
      </Hints>
    </SourceProxy>
  </ProxyGroup>
</ServerManagerConfiguration>
