<root BTCPP_format="4">
  <BehaviorTree ID="More">
    <TestAction name="W2" outcomes="R,R,S"/>
  </BehaviorTree>
</root>
