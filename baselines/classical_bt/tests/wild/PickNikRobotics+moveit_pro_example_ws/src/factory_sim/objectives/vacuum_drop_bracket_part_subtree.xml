<?xml version="1.0" encoding="UTF-8" ?>
<root BTCPP_format="4" main_tree_to_execute="Vacuum Drop Bracket Part Subtree">
  <!--//////////-->
  <BehaviorTree
    ID="Vacuum Drop Bracket Part Subtree"
    _description="Assuming the vacuum gripper is engaged with a bracket part, moves over the right bin and drops the part."
  >
    <Control ID="Sequence">
      <!--The drop pose is at a 5 degree tilt so it doesn't drop straight into the bin or on top of another part. Simulator instabilities can cause parts to jump when dropped perfectly flat.-->
      <Action
        ID="CreatePoseStamped"
        reference_frame="world"
        pose_stamped="{drop_pose}"
        orientation_xyzw="-0.706; -0.706; -0.031; -0.031"
        position_xyz="0.23;0.54;0.65"
      />
      <Action
        ID="InitializeMTCTask"
        task="{mtc_task}"
        task_id="drop_task"
        timeout="-1.000000"
      />
      <Action ID="SetupMTCCurrentState" task="{mtc_task}" />
      <Action
        ID="SetupMTCSetCollisionRule"
        name_a="link_5"
        name_b="link_6"
        allow_collision="true"
        task="{mtc_task}"
      />
      <Action
        ID="SetupMTCSetCollisionRule"
        name_a="link_5"
        name_b="suction_gripper"
        allow_collision="true"
        task="{mtc_task}"
      />
      <Action
        ID="SetupMTCSetCollisionRule"
        name_a="link_6"
        name_b="suction_gripper"
        allow_collision="true"
        task="{mtc_task}"
      />
      <Action
        ID="SetupMTCPlanToPose"
        acceleration_scale_factor="0.5"
        ik_frame="tool0"
        link_padding="0.0100000"
        max_iterations="5000"
        monitored_stage="current state"
        planning_group_name="manipulator"
        target_pose="{drop_pose}"
        task="{mtc_task}"
        trajectory_sampling_rate="100"
        velocity_scale_factor="1.000000"
      />
      <Action ID="PlanMTCTask" solution="{mtc_solution}" task="{mtc_task}" />
      <SubTree
        ID="Execute MTC Solution"
        solution="{mtc_solution}"
        goal_duration_tolerance="-1.0"
      />
      <SubTree ID="Deactivate Vacuum" _collapsed="true" />
      <SubTree
        ID="Detach and Remove Tool"
        _collapsed="true"
        tool_name="single_bracket_part"
      />
    </Control>
  </BehaviorTree>
  <TreeNodesModel>
    <SubTree ID="Vacuum Drop Bracket Part Subtree">
      <MetadataFields>
        <Metadata runnable="false" />
        <Metadata subcategory="Motion - Execute" />
      </MetadataFields>
    </SubTree>
  </TreeNodesModel>
</root>
