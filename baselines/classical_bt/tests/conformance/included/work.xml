<root BTCPP_format="4">
  <include path="more.xml"/>
  <BehaviorTree ID="Work">
    <Sequence>
      <TestAction name="W1" outcomes="R,S"/>
      <SubTree ID="More"/>
    </Sequence>
  </BehaviorTree>
</root>
