<root BTCPP_format="4">
  <BehaviorTree ID="Main">
    <Sequence><Fallback><TestCondition name="W" outcomes="F,S,S,F,F,S"/><SetBlackboard value="go" output_key="x"/></Fallback><SkipUnlessUpdated entry="x"><TestAction name="A" outcomes="R,S,F,S"/></SkipUnlessUpdated><TestAction name="B" outcomes="S"/></Sequence>
  </BehaviorTree>
</root>
