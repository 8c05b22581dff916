<root BTCPP_format="4" main_tree_to_execute="Navigation">
  <BehaviorTree ID="Navigation">
    <Sequence>
      <GenerateTourProblem problem="{problem}"/>
      <PlanTour problem="{problem}" tour="{tour}" length="{tour_length}"/>
      <Repeat num_cycles="{tour_length}">
        <Sequence>
          <NextTarget tour="{tour}" target="{target}"/>
          <NavigateTo target="{target}" visited="{visited}"/>
        </Sequence>
      </Repeat>
    </Sequence>
  </BehaviorTree>
</root>
