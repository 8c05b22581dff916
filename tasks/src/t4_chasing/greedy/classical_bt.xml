<root BTCPP_format="4" main_tree_to_execute="Chasing">
  <BehaviorTree ID="Chasing">
    <ReactiveFallback>
      <TargetCaught/>
      <KeepRunningUntilFailure>
        <Sequence>
          <UpdateBelief belief="{belief}" observation="{observation}"/>
          <PlanMove belief="{belief}" observation="{observation}" move="{move}"/>
          <ExecuteMove move="{move}"/>
        </Sequence>
      </KeepRunningUntilFailure>
    </ReactiveFallback>
  </BehaviorTree>
</root>
