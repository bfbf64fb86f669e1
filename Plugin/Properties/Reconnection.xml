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
