<root BTCPP_format="4">
  <BehaviorTree ID="Main">
    <ReactiveSequence>
      <TestCondition name="Ok" outcomes="S,S,S,S,F,S"/>
      <AsyncSequence>
        <TestAction name="A" outcomes="S"/>
        <TestAction name="B" outcomes="R,S"/>
        <TestCondition name="C" outcomes="S,S,F"/>
        <TestAction name="D" outcomes="S"/>
      </AsyncSequence>
    </ReactiveSequence>
  </BehaviorTree>
</root>
