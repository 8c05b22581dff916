<root BTCPP_format="4" main_tree_to_execute="Patrol">
  <BehaviorTree ID="Patrol">
    <Sequence>
      <GenerateTourProblem problem="{problem}"/>
      <PlanTour problem="{problem}" tour="{tour}"/>
      <ReactiveFallback>
        <ReactiveSequence>
          <ObstacleNear hazard="{hazard}"/>
          <Evade hazard="{hazard}"/>
        </ReactiveSequence>
        <SubTree ID="Tour" tour="{tour}" visited="{visited}" error="{error}"/>
      </ReactiveFallback>
    </Sequence>
  </BehaviorTree>
  <BehaviorTree ID="Tour">
    <Fallback>
      <KeepRunningUntilFailure>
        <Sequence>
          <NextStop tour="{tour}" visited="{visited}" stop="{stop}"/>
          <NavigateTo stop="{stop}" visited="{visited}"/>
        </Sequence>
      </KeepRunningUntilFailure>
      <TourDone tour="{tour}" visited="{visited}"/>
    </Fallback>
  </BehaviorTree>
</root>
