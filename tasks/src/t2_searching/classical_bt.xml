<root BTCPP_format="4" main_tree_to_execute="Searching">
  <BehaviorTree ID="Searching">
    <ReactiveFallback>
      <ReactiveSequence>
        <ObstacleNear hazard="{hazard}"/>
        <Evade hazard="{hazard}"/>
      </ReactiveSequence>
      <ReactiveSequence>
        <TargetSeen target="{target}"/>
        <Approach target="{target}"/>
      </ReactiveSequence>
      <ReactiveSequence>
        <SearchGoal goal="{goal}"/>
        <Search goal="{goal}"/>
      </ReactiveSequence>
    </ReactiveFallback>
  </BehaviorTree>
</root>
