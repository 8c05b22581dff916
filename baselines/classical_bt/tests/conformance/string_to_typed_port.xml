<root BTCPP_format="4" trace_entries="v">
  <BehaviorTree ID="Main">
    <Sequence>
      <SetBlackboard value="2" output_key="v"/>
      <Switch2 variable="{v}" case_1="1" case_2="2">
        <TestAction name="One" outcomes="S"/>
        <TestAction name="Two" outcomes="S"/>
        <TestAction name="Other" outcomes="S"/>
      </Switch2>
      <Repeat num_cycles="{v}">
        <TestAction name="A" outcomes="R,S"/>
      </Repeat>
    </Sequence>
  </BehaviorTree>
</root>
