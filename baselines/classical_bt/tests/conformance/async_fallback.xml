<root BTCPP_format="4">
  <BehaviorTree ID="Main">
    <ReactiveSequence>
      <TestCondition name="Ok" outcomes="S,S,F,S"/>
      <AsyncFallback>
        <TestAction name="A" outcomes="F"/>
        <TestCondition name="B" outcomes="F,F,S"/>
        <TestAction name="C" outcomes="R,F,S"/>
      </AsyncFallback>
    </ReactiveSequence>
  </BehaviorTree>
</root>
