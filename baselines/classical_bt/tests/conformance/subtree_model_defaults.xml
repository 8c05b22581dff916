<root BTCPP_format="4" main_tree_to_execute="Main" trace_entries="count">
  <BehaviorTree ID="Main" _description="a SubTree that remaps nothing takes its model's defaults">
    <Sequence>
      <Script code="count := 0"/>
      <SubTree ID="Work" _collapsed="true"/>
    </Sequence>
  </BehaviorTree>
  <BehaviorTree ID="Work">
    <Repeat num_cycles="{cycles}">
      <Sequence>
        <TestAction name="A" outcomes="R,S"/>
        <Script code="total += 1"/>
      </Sequence>
    </Repeat>
  </BehaviorTree>
  <TreeNodesModel>
    <SubTree ID="Work" editable="true">
      <input_port name="cycles" default="3">how many times A runs</input_port>
      <inout_port name="total" default="{count}"/>
    </SubTree>
  </TreeNodesModel>
</root>
