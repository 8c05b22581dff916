<root BTCPP_format="4" main_tree_to_execute="Retract">
  <!--//////////-->
  <BehaviorTree
    ID="Retract"
    _description="Move back a distance in the tool frame"
    distance="0.1"
  >
    <Control ID="Sequence" name="TopLevelSequence">
      <Action ID="InitializeMTCTask" task_id="retract" task="{mtc_task}" />
      <Action ID="SetupMTCCurrentState" task="{mtc_task}" />
      <Action
        ID="SetupMTCMoveAlongFrameAxis"
        axis_frame="tool0"
        axis_z="-1"
        max_distance="{distance}"
        min_distance="{distance}"
        hand_frame="tool0"
        acceleration_scale="0.5"
        axis_x="0.000000"
        axis_y="0.000000"
        ignore_environment_collisions="{ignore_environment_collisions}"
        planning_group_name="manipulator"
        velocity_scale="0.5"
        task="{mtc_task}"
      />
      <Action ID="PlanMTCTask" task="{mtc_task}" solution="{mtc_solution}" />
      <SubTree
        ID="Execute MTC Solution"
        solution="{mtc_solution}"
        goal_duration_tolerance="-1.0"
      />
    </Control>
  </BehaviorTree>
  <TreeNodesModel>
    <SubTree ID="Retract">
      <MetadataFields>
        <Metadata runnable="false" />
        <Metadata subcategory="Motion - Execute" />
      </MetadataFields>
      <inout_port name="distance" default="0.1" />
      <inout_port name="ignore_environment_collisions" default="false" />
    </SubTree>
  </TreeNodesModel>
</root>
