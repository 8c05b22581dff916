<?xml version="1.0" encoding="UTF-8" ?>
<root BTCPP_format="4" main_tree_to_execute="Write PickNik">
  <!--//////////-->
  <BehaviorTree
    ID="Write PickNik"
    _description=""
    _favorite="true"
    _hardcoded="false"
  >
    <Control ID="Sequence">
      <SubTree ID="Move to Waypoint" _collapsed="true" waypoint_name="Home" />
      <Action
        ID="CreatePoseStamped"
        reference_frame="base_link"
        position_xyz="0.4;0.5;0.09"
        orientation_xyzw="0.7073883;-0.7068252;0.0000327;0.0000328"
        pose_stamped="{pose_stamped}"
      />
      <Control ID="Parallel" success_count="1" failure_count="1">
        <Action
          ID="PublishTF"
          pose="{pose_stamped}"
          child_frame_id="local"
          publish_rate="50"
        />
        <Control ID="Sequence" name="TopLevelSequence">
          <Action
            ID="SwitchController"
            activate_controllers="joint_trajectory_admittance_controller"
            activate_asap="true"
            automatic_deactivation="true"
            controller_list_action_name="/controller_manager/list_controllers"
            controller_switch_action_name="/controller_manager/switch_controller"
            strictness="1"
            timeout="0.000000"
          />
          <Action
            ID="LoadPoseStampedVectorFromYaml"
            file_path="write_picknik_waypoints.yaml"
            output="{pose_stamped_msgs}"
          />
          <Action
            ID="VisualizePath"
            marker_lifetime="0.000000"
            marker_name="path"
            path="{pose_stamped_msgs}"
            pose_marker_size="0.100000"
            show_poses="false"
          />
          <Control ID="Fallback">
            <Action
              ID="PlanCartesianPath"
              path="{pose_stamped_msgs}"
              planning_group_name="manipulator"
              tip_links="grasp_link"
              tip_offset="0.0;0.0;0.01;0.0;0.0;0.0"
              position_only="false"
              blending_radius="0.001"
              trajectory_timing="[{mode: time_optimal, velocity_scale_factor: 0.5, acceleration_scale_factor: 0.5}]"
              joint_trajectory_msg="{joint_trajectory_msg}"
              debug_solution="{debug_solution}"
              ik_cartesian_space_density="0.010000"
              ik_joint_space_density="0.100000"
            />
            <Action
              ID="WaitForMTCSolutionApproval"
              solution="{debug_solution}"
              cartesian_path_links="grasp_link"
            />
          </Control>
          <Action ID="ExecuteTrajectory" />
        </Control>
      </Control>
    </Control>
  </BehaviorTree>
  <TreeNodesModel>
    <SubTree ID="Write PickNik">
      <MetadataFields>
        <Metadata subcategory="Application - Advanced Examples" />
      </MetadataFields>
    </SubTree>
  </TreeNodesModel>
</root>
