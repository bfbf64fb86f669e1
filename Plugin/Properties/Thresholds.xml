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
