<?xml version="1.0" encoding="UTF-8" ?>
<root BTCPP_format="4" main_tree_to_execute="Navigate to Clicked Point">
  <!--//////////-->
  <BehaviorTree
    ID="Navigate to Clicked Point"
    _description="Navigate to a point clicked by the user in the UI"
    _favorite="true"
  >
    <Control ID="Sequence" name="TopLevelSequence">
      <Action ID="SetInitialPose" robot_frame_id="ridgeback_base_link" />
      <Action
        ID="CreatePoseStamped"
        reference_frame="base_link"
        pose_stamped="{start}"
      />
      <Action
        ID="SwitchController"
        activate_controllers="platform_velocity_controller_nav2"
        deactivate_controllers="velocity_force_controller;joint_trajectory_controller;platform_velocity_controller"
      />
      <Action
        ID="GetPoseFromUser"
        is_normal="true"
        pose_prompt="Choose a goal waypoint by clicking in the 3D Visualization pane"
        user_pose="{goal}"
        view_name="Visualization"
      />
      <Action
        ID="ComputePathToPoseAction"
        action_name="/compute_path_to_pose"
        goal="{goal}"
        ignore_stamp_time="true"
        path="{path}"
        planning_time="{planning_time}"
        start="{start}"
        timeout_sec="-1.000000"
        use_start="false"
        planner_id="GridBased"
      />
      <Action ID="WaitForUserPathApproval" path="{path}" />
      <Action
        ID="FollowPathAction"
        action_name="/follow_path"
        controller_id="FollowPath"
        distance_to_goal="{distance_to_goal}"
        goal_checker_id="general_goal_checker"
        path="{path}"
        speed="{speed}"
        timeout_sec="-1.000000"
      />
      <Action
        ID="SwitchController"
        activate_controllers="joint_trajectory_controller"
      />
    </Control>
  </BehaviorTree>
  <TreeNodesModel>
    <SubTree ID="Navigate to Clicked Point">
      <MetadataFields>
        <Metadata runnable="true" />
        <Metadata subcategory="Navigation" />
      </MetadataFields>
    </SubTree>
  </TreeNodesModel>
</root>
