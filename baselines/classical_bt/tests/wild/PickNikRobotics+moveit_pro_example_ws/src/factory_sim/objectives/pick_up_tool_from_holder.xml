<?xml version="1.0" encoding="UTF-8" ?>
<root BTCPP_format="4" main_tree_to_execute="Pick Up Tool from Holder">
  <!--//////////-->
  <BehaviorTree
    ID="Pick Up Tool from Holder"
    _description="Pick up the tool from the tool holder"
  >
    <Control ID="Sequence" name="TopLevelSequence">
      <Action
        ID="MoveGripperAction"
        position="1"
        gripper_command_action_name="/tool_attach_controller/gripper_cmd"
        timeout="10"
      />
      <Action
        ID="CreatePoseStamped"
        reference_frame="{tool_attach_site}"
        position_xyz="0;0;-0.1"
        pose_stamped="{approach_pose}"
      />
      <Action ID="InitializeMTCTask" task_id="pick_up_tool" task="{mtc_task}" />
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
        link_padding="0.001000"
        max_iterations="5000"
        monitored_stage="current state"
        planning_group_name="manipulator"
        target_pose="{approach_pose}"
        trajectory_sampling_rate="100"
        velocity_scale_factor="0.5"
        task="{mtc_task}"
      />
      <Action
        ID="SetupMTCMoveAlongFrameAxis"
        hand_frame="tool0"
        max_distance="0.1"
        min_distance="0.1"
        axis_frame="tool0"
        acceleration_scale="0.5"
        axis_x="0.000000"
        axis_y="0.000000"
        axis_z="1.000000"
        ignore_environment_collisions="true"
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
      <Action
        ID="AttachURDF"
        parent_link_name="tool0"
        urdf_name="{tool_name}"
        allowed_collision_links="link_5;link_6"
      />
      <SubTree ID="Retract" _collapsed="true" distance="0.35" />
    </Control>
  </BehaviorTree>
  <TreeNodesModel>
    <SubTree ID="Pick Up Tool from Holder">
      <MetadataFields>
        <Metadata subcategory="Grasping" />
        <Metadata runnable="false" />
      </MetadataFields>
      <inout_port name="tool_attach_site" default="" />
      <inout_port name="tool_name" default="" />
    </SubTree>
  </TreeNodesModel>
</root>
