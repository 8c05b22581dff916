<?xml version="1.0" encoding="utf-8" ?>
<root BTCPP_format="4" main_tree_to_execute="Move to Pose No Preview">
  <BehaviorTree
    ID="Move to Pose No Preview"
    _description="Plan and execute motion to a Cartesian coordinate pose in a ROS message type, using inverse kinematics."
    target_pose="{target_pose}"
  >
    <Control ID="Sequence">
      <Action
        ID="SwitchController"
        activate_controllers="joint_trajectory_controller"
      />
      <Action
        ID="InitializeMTCTask"
        task_id="move_to_pose"
        task="{move_to_pose_task}"
      />
      <Action ID="SetupMTCCurrentState" task="{move_to_pose_task}" />
      <Action
        ID="SetupMTCPlanToPose"
        ik_frame="grasp_link"
        planning_group_name="manipulator"
        target_pose="{target_pose}"
        task="{move_to_pose_task}"
        monitored_stage="current state"
        acceleration_scale_factor="1.000000"
        link_padding="0.000000"
        max_iterations="5000"
        trajectory_sampling_rate="100"
        velocity_scale_factor="1.000000"
      />
      <Action
        ID="PlanMTCTask"
        solution="{move_to_pose_solution}"
        task="{move_to_pose_task}"
      />
      <Action
        ID="ExecuteMTCSolution"
        solution="{move_to_pose_solution}"
        execution_pipeline="jtc"
        controller_action_name="/joint_trajectory_controller/follow_joint_trajectory"
        goal_duration_tolerance="-1.000000"
      />
    </Control>
  </BehaviorTree>
  <TreeNodesModel>
    <SubTree ID="Move to Pose No Preview">
      <inout_port name="target_pose" default="{target_pose}" />
      <MetadataFields>
        <Metadata subcategory="Motion - Execute" />
        <Metadata runnable="false" />
      </MetadataFields>
    </SubTree>
  </TreeNodesModel>
</root>
