<root BTCPP_format="4">
  <BehaviorTree ID="Main">
    <Sequence><Switch3 variable="{unset}" case_1="1" case_3="3"><TestAction name="A" outcomes="S"/><TestAction name="B" outcomes="S"/><TestAction name="C" outcomes="S"/><TestAction name="D" outcomes="R,S,F"/></Switch3><SetBlackboard value="3" output_key="other"/><Switch4 variable="{other}" case_2="3"><TestAction name="E" outcomes="S"/><TestAction name="F" outcomes="K,S"/><TestAction name="G" outcomes="S"/><TestAction name="H" outcomes="S"/><TestAction name="I" outcomes="S"/></Switch4><Switch5 variable="{other}" case_5="3.0"><TestAction name="J1" outcomes="S"/><TestAction name="J2" outcomes="S"/><TestAction name="J3" outcomes="S"/><TestAction name="J4" outcomes="S"/><TestAction name="J5" outcomes="F,S"/><TestAction name="JD" outcomes="S"/></Switch5></Sequence>
  </BehaviorTree>
</root>
