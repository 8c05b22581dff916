<root BTCPP_format="4">
  <BehaviorTree ID="Main">
    <LoopString queue="1;1;2;9;2" value="{v}" if_empty="FAILURE"><Switch2 variable="{v}" case_1="1" case_2="2"><TestAction name="A" outcomes="R,R,S"/><TestAction name="B" outcomes="R"/><TestAction name="D" outcomes="R,S"/></Switch2></LoopString>
  </BehaviorTree>
</root>
