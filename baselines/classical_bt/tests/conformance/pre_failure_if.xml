<root BTCPP_format="4" trace_entries="n">
  <BehaviorTree ID="Main">
    <Sequence>
      <RunOnce><Script code="n := 0"/></RunOnce>
      <Script code="n += 1"/>
      <Sequence _failureIf="n &gt;= 3 &amp;&amp; n &lt;= 5">
        <TestAction name="A" outcomes="S,R,S"/>
        <TestCondition name="C" outcomes="S"/>
      </Sequence>
    </Sequence>
  </BehaviorTree>
</root>
