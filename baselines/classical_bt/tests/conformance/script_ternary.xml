<root BTCPP_format="4" trace_entries="score grade passed">
  <BehaviorTree ID="Main">
    <Sequence>
      <RunOnce><Script code="score := 10"/></RunOnce>
      <Script code="score += 15; grade := score &gt;= 90 ? 'A' : (score &gt;= 50 ? 'B' : 'C'); passed := grade != 'C' ? true : false"/>
      <TestCondition name="Check" outcomes="S"/>
    </Sequence>
  </BehaviorTree>
</root>
