<root BTCPP_format="4" trace_entries="sum last">
  <BehaviorTree ID="Main">
    <Sequence>
      <RunOnce><Script code="sum := 0; last := 0"/></RunOnce>
      <LoopInt queue="1;2;3" value="{v}">
        <Sequence>
          <Script code="sum += v; last = v"/>
          <TestAction name="Each" outcomes="S,R,S"/>
        </Sequence>
      </LoopInt>
    </Sequence>
  </BehaviorTree>
</root>
