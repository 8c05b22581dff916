<root BTCPP_format="4" main_tree_to_execute="Demo">
  <BehaviorTree ID="Demo">
    <ReactiveFallback>
      <Reached/>
      <RetryUntilSuccessful num_attempts="3">
        <Sequence>
          <Inverter>
            <AlwaysFailure/>
          </Inverter>
          <AlwaysSuccess/>
        </Sequence>
      </RetryUntilSuccessful>
    </ReactiveFallback>
  </BehaviorTree>
</root>
