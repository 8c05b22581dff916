<?xml version="1.0" encoding="UTF-8" ?>
<root
  BTCPP_format="4"
  main_tree_to_execute="Drop Bracket Part in Right Bin Subtree"
>
  <!--//////////-->
  <BehaviorTree
    ID="Drop Bracket Part in Right Bin Subtree"
    _description="Drops the bracket part into the right bin, using an intermediate pose."
  >
    <Control ID="Sequence" name="Move to the right bin to drop">
      <!--The drop pose is at a 5 degree tilt so it doesn't drop straight into the bin or on top of another part. Simulator instabilities can cause parts to jump when dropped perfectly flat.-->
      <Action
        ID="CreatePoseStamped"
        reference_frame="world"
        pose_stamped="{drop_pose}"
        orientation_xyzw="-0.706; -0.706; -0.031; -0.031"
        position_xyz="0.23;0.54;0.65"
      />
      <Action
        ID="VisualizePose"
        marker_lifetime="0.000000"
        marker_name="pose_of_interest"
        marker_size="0.100000"
        pose="{drop_pose}"
        marker_text="bin drop pose"
      />
      <Action
        ID="RetrieveWaypoint"
        joint_group_name="manipulator"
        waypoint_joint_state="{midpoint_move}"
        waypoint_name="Intermediate Jig Pose"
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
        ID="SetupMTCPlanToRobotState"
        acceleration_scale_factor="1"
        joint_state="{midpoint_move}"
        link_padding="0.0100000"
        max_iterations="5000"
        planning_group_name="manipulator"
        seed="0"
        task="{mtc_task}"
        trajectory_sampling_rate="100"
        velocity_scale_factor="1.000000"
      />
      <Action
        ID="SetupMTCPlanToPose"
        ik_frame="tool0"
        link_padding="0.0100000"
        max_iterations="5000"
        monitored_stage="current state"
        planning_group_name="manipulator"
        target_pose="{drop_pose}"
        task="{mtc_task}"
        trajectory_sampling_rate="100"
        velocity_scale_factor="1.000000"
        acceleration_scale_factor="0.5"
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
        tool_name="{part_name}"
      />
    </Control>
  </BehaviorTree>
  <TreeNodesModel>
    <SubTree ID="Drop Bracket Part in Right Bin Subtree">
      <MetadataFields>
        <Metadata runnable="false" />
        <Metadata subcategory="Motion - Execute" />
      </MetadataFields>
      <inout_port name="part_name" default="{part_name}" type="std::string">
        Name to use for the part URDF attached to the suction gripper.
      </inout_port>
    </SubTree>
  </TreeNodesModel>
</root>
