<root BTCPP_format="4">
  <BehaviorTree ID="Main">
    <Fallback><LoopInt queue="" value="{i}" if_empty="SKIPPED"><TestAction name="A" outcomes="S"/></LoopInt><LoopInt queue="5" if_empty="FAILURE"><TestAction name="B" outcomes="S,F"/></LoopInt><LoopString queue="only" value="{s}"><TestAction name="C" outcomes="F,S"/></LoopString></Fallback>
  </BehaviorTree>
</root>
