<root BTCPP_format="4">
  <BehaviorTree ID="Main">
    <Sequence><Fallback><WasEntryUpdated entry="x"/><TestAction name="NotYet" outcomes="S"/></Fallback><TestAction name="Write" outcomes="S,S,F,S"/><SetBlackboard value="1" output_key="x"/><Fallback><WasEntryUpdated entry="x"/><TestAction name="Stale" outcomes="S"/></Fallback><UnsetBlackboard key="x"/><Fallback><WasEntryUpdated entry="x"/><TestAction name="Gone" outcomes="S"/></Fallback></Sequence>
  </BehaviorTree>
</root>
