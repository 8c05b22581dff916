<root BTCPP_format="4">
  <BehaviorTree ID="Main">
    <Sequence><LoopString queue="a;7;3.0;x;b;1abc;2.5" value="{v}"><Switch6 variable="{v}" case_1="a" case_2="7.0" case_3="3" case_4="b" case_5="1" case_6="2"><TestAction name="C1" outcomes="S"/><TestAction name="C2" outcomes="S,F"/><TestAction name="C3" outcomes="S"/><TestAction name="C4" outcomes="K"/><TestAction name="C5" outcomes="S"/><TestAction name="C6" outcomes="S"/><TestAction name="D" outcomes="S"/></Switch6></LoopString><TestAction name="End" outcomes="S"/></Sequence>
  </BehaviorTree>
</root>
