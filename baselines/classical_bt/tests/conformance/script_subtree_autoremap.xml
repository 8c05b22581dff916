<root BTCPP_format="4" main_tree_to_execute="Main" trace_entries="count limit result">
  <BehaviorTree ID="Main">
    <Sequence>
      <RunOnce><Script code="count := 0; limit := 3"/></RunOnce>
      <SubTree ID="Counter" _autoremap="true"/>
      <SubTree ID="Report" total="{count}" out="{result}"/>
    </Sequence>
  </BehaviorTree>
  <BehaviorTree ID="Counter">
    <Sequence>
      <Script code="count += 1; _local := count * 2"/>
      <ScriptCondition code="_local &lt;= 2 * limit"/>
    </Sequence>
  </BehaviorTree>
  <BehaviorTree ID="Report">
    <Script code="out := 'count=' .. total"/>
  </BehaviorTree>
</root>
