<root BTCPP_format="4" main_tree_to_execute="Exploration">
  <BehaviorTree ID="Exploration">
    <Sequence>
      <PlanOperator node="{node}" operator="{operator}" location="{location}"/>
      <Fallback>
        <KeepRunningUntilFailure>
          <Sequence>
            <ScriptCondition code="operator != 'done'"/>
            <Switch5 variable="{operator}" case_1="go_explore_a" case_2="go_explore_b"
                     case_3="look" case_4="declare_explore_a" case_5="declare_explore_b">
              <DriveTo area="explore_a" node="{node}"/>
              <DriveTo area="explore_b" node="{node}"/>
              <LookInto area="{location}" node="{node}" observation="{observation}"/>
              <Sequence>
                <DriveTo area="explore_a" node="{node}"/>
                <PlaceObject area="explore_a"/>
                <Approach area="explore_a" declared="{declared}"/>
              </Sequence>
              <Sequence>
                <DriveTo area="explore_b" node="{node}"/>
                <PlaceObject area="explore_b"/>
                <Approach area="explore_b" declared="{declared}"/>
              </Sequence>
              <AlwaysFailure/>
            </Switch5>
            <NextOperator node="{node}" observation="{observation}" operator="{operator}"
                          location="{location}"/>
          </Sequence>
        </KeepRunningUntilFailure>
        <ScriptCondition code="operator == 'done'"/>
      </Fallback>
    </Sequence>
  </BehaviorTree>
</root>
