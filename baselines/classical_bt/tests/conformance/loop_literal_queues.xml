<root BTCPP_format="4">
  <BehaviorTree ID="Main">
    <Sequence><LoopInt queue="1;2;3" value="{i}"><Switch2 variable="{s}" case_1="x"><TestAction name="I1" outcomes="S"/><TestAction name="I2" outcomes="S,R,S,F"/><TestAction name="ID" outcomes="S"/></Switch2></LoopInt><LoopDouble queue="1.5;2" value="{d}"><TestAction name="D" outcomes="K,S"/></LoopDouble><LoopBool queue="true;0" value="{b}" if_empty="SKIPPED"><TestAction name="B" outcomes="S"/></LoopBool><TestAction name="End" outcomes="S"/></Sequence>
  </BehaviorTree>
</root>
