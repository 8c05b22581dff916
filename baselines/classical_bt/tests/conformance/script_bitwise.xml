<root BTCPP_format="4" trace_entries="flags masked toggled neg">
  <BehaviorTree ID="Main">
    <Sequence>
      <RunOnce><Script code="flags := 0x01"/></RunOnce>
      <Script code="flags = flags | (flags * 2); masked := flags &amp; 0x0C; toggled := flags ^ 0xFF; neg := ~flags"/>
      <ScriptCondition code="flags &lt; 0x40"/>
    </Sequence>
  </BehaviorTree>
</root>
