<root BTCPP_format="4" main_tree_to_execute="Chasing">
  <BehaviorTree ID="Chasing">
    <ReactiveFallback>
      <TargetCaught/>
      <KeepRunningUntilFailure>
        <Sequence>
          <UpdateBelief belief="{belief}" look="{look}"/>
          <PlanMove belief="{belief}" look="{look}" move="{move}"/>
          <ExecuteMove move="{move}"/>
        </Sequence>
      </KeepRunningUntilFailure>
    </ReactiveFallback>
  </BehaviorTree>
</root>
