<root BTCPP_format="4" trace_entries="k">
  <BehaviorTree ID="Main">
    <Sequence>
      <RunOnce><Script code="k := 0"/></RunOnce>
      <Inverter>
        <KeepRunningUntilFailure>
          <Sequence>
            <Script code="k += 1"/>
            <ScriptCondition code="k &lt; 4"/>
          </Sequence>
        </KeepRunningUntilFailure>
      </Inverter>
    </Sequence>
  </BehaviorTree>
</root>
