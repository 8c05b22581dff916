<?xml version="1.0" encoding="UTF-8" ?>
<root BTCPP_format="4" main_tree_to_execute="Move to a StampedPose">
  <BehaviorTree
    ID="Move to a StampedPose"
    _description="Uses inverse kinematics to move the robot tip to a given pose"
  >
    <Control ID="Fallback" name="root">
      <Control ID="Sequence">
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
          acceleration_scale_factor="1.000000"
          link_padding="0.000000"
          max_iterations="5000"
          monitored_stage="current state"
          trajectory_sampling_rate="100"
          velocity_scale_factor="1.000000"
        />
        <Action
          ID="PlanMTCTask"
          solution="{move_to_pose_solution}"
          task="{move_to_pose_task}"
        />
        <SubTree
          ID="Wait for Trajectory Approval if User Available"
          solution="{move_to_pose_solution}"
        />
        <SubTree
          ID="Execute MTC Solution (JTC)"
          controller_names="{controller_names}"
          solution="{move_to_pose_solution}"
          controller_action_name="/joint_trajectory_controller/follow_joint_trajectory"
          goal_duration_tolerance="-1.0"
        />
        <Action
          ID="PublishEmpty"
          topic="/studio_ui/motion_ended"
          queue_size="1"
          use_best_effort="false"
        />
      </Control>
      <Control ID="Sequence">
        <Action
          ID="PublishEmpty"
          topic="/studio_ui/motion_ended"
          queue_size="1"
          use_best_effort="false"
        />
        <Action ID="AlwaysFailure" />
      </Control>
    </Control>
  </BehaviorTree>
  <TreeNodesModel>
    <SubTree ID="Move to a StampedPose">
      <MetadataFields>
        <Metadata subcategory="Motion - Execute" />
        <Metadata runnable="false" />
      </MetadataFields>
      <inout_port
        name="controller_names"
        default="/joint_trajectory_controller"
      />
      <inout_port name="target_pose" default="{pose_stamped}" />
    </SubTree>
  </TreeNodesModel>
</root>
