<root BTCPP_format="4">
  <BehaviorTree ID="Main">
    <Sequence><SetBlackboard value="p;q" output_key="queue"/><Repeat num_cycles="2"><LoopString queue="{queue}" value="{v}"><Switch2 variable="{v}" case_1="p" case_2="q"><TestAction name="P" outcomes="S,F,S"/><TestAction name="Q" outcomes="R,S"/><TestAction name="D" outcomes="S"/></Switch2></LoopString></Repeat><TestAction name="End" outcomes="S"/></Sequence>
  </BehaviorTree>
</root>
