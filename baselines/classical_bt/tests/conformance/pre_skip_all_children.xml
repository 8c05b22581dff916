<root BTCPP_format="4" trace_entries="n">
  <BehaviorTree ID="Main">
    <Fallback>
      <Sequence>
        <Script code="n := 1" _skipIf="true"/>
        <TestAction name="A" outcomes="F" _skipIf="1 &lt; 2"/>
      </Sequence>
      <TestAction name="B" outcomes="S"/>
    </Fallback>
  </BehaviorTree>
</root>
