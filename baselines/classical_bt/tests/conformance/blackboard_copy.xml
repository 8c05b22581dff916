<root BTCPP_format="4">
  <BehaviorTree ID="Main">
    <Sequence><LoopInt queue="4;5" value="{n}"><Sequence><SetBlackboard value="{n}" output_key="m"/><Fallback><Inverter><WasEntryUpdated entry="m"/></Inverter><TestAction name="Copied" outcomes="S"/></Fallback></Sequence></LoopInt><Fallback><SetBlackboard value="{never}" output_key="m"/><TestAction name="EmptySource" outcomes="S"/></Fallback></Sequence>
  </BehaviorTree>
</root>
