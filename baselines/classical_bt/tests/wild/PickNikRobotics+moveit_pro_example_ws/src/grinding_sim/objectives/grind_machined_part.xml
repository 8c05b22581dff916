<?xml version="1.0" encoding="utf-8" ?>
<root BTCPP_format="4" main_tree_to_execute="Grind Machined Part">
  <!--//////////-->
  <BehaviorTree ID="Grind Machined Part" _description="" _favorite="true">
    <Control ID="Sequence" name="TopLevelSequence">
      <Action ID="ClearSnapshot" />
      <!--View workspace and register part-->
      <SubTree
        ID="Move to Waypoint"
        _collapsed="true"
        controller_action_server="/joint_trajectory_admittance_controller/follow_joint_trajectory"
        controller_names="joint_trajectory_admittance_controller"
        joint_group_name="manipulator"
        waypoint_name="Retract"
        name="View Workspace"
      />
      <SubTree
        ID="Register Machined Part"
        _collapsed="true"
        registered_pose="{registered_pose}"
      />
      <SubTree ID="Take Snapshot" _collapsed="true" />
      <!--Publish frame of registered part so we can plan in reference to it-->
      <Control ID="Fallback">
        <Decorator ID="Timeout" msec="500">
          <Action
            ID="PublishTF"
            pose="{registered_pose}"
            publish_rate="50"
            child_frame_id="registered_pose"
          />
        </Decorator>
        <Action ID="AlwaysSuccess" />
      </Control>
      <!--Move the tool to a pose near the part-->
      <SubTree
        ID="Move to Waypoint"
        _collapsed="true"
        controller_action_server="/joint_trajectory_admittance_controller/follow_joint_trajectory"
        controller_names="joint_trajectory_admittance_controller"
        joint_group_name="manipulator"
        waypoint_name="Pre Grind"
      />
      <!--Load grinding poses-->
      <Action
        ID="LoadPoseStampedVectorFromYaml"
        output="{grinding_poses}"
        file_path="grinding_poses.yaml"
      />
      <!--Visualize grinding poses-->
      <Action ID="Script" code="pose_count := 0" />
      <Decorator
        ID="ForEach"
        vector_in="{grinding_poses}"
        out="{target_pose}"
        index="{index}"
      >
        <Control ID="Sequence">
          <Action
            ID="VisualizePose"
            marker_name="{pose_count}"
            pose="{target_pose}"
            marker_lifetime="0.000000"
            marker_size="0.100000"
          />
          <Action ID="Script" code="pose_count += 1" />
        </Control>
      </Decorator>
      <!--Plan a Cartesian path that moves the tool tip through the grinding poses-->
      <Action
        ID="PlanCartesianPath"
        blending_radius="0.020000"
        ik_cartesian_space_density="0.010000"
        ik_joint_space_density="0.100000"
        path="{grinding_poses}"
        planning_group_name="manipulator"
        position_only="false"
        tip_links="grasp_link"
        trajectory_timing="[{mode: cartesian_trapezoidal, max_translational_velocity: 0.05, max_rotational_velocity: 0.5, max_translational_acceleration: 0.1, max_rotational_acceleration: 1.0, trajectory_sampling_rate: 100}]"
        debug_solution="{debug_solution}"
        joint_trajectory_msg="{joint_trajectory_msg}"
      />
      <!--Wait for user to approve the grinding path and then execute it-->
      <Action ID="WaitForMTCSolutionApproval" solution="{debug_solution}" />
      <Action ID="ExecuteTrajectory" />
      <!--Move away from the part after completing the grinding path-->
      <SubTree
        ID="Move to Waypoint"
        _collapsed="true"
        controller_action_server="/joint_trajectory_admittance_controller/follow_joint_trajectory"
        controller_names="joint_trajectory_admittance_controller"
        joint_group_name="manipulator"
        waypoint_name="Approach"
      />
    </Control>
  </BehaviorTree>
  <TreeNodesModel>
    <SubTree ID="Grind Machined Part">
      <MetadataFields>
        <Metadata runnable="true" />
        <Metadata subcategory="Application - Grinding" />
      </MetadataFields>
      <MetadataFields>
        <Metadata runnable="true" />
        <Metadata subcategory="Application - Grinding" />
      </MetadataFields>
      <MetadataFields>
        <Metadata runnable="true" />
        <Metadata subcategory="Application - Grinding" />
      </MetadataFields>
    </SubTree>
  </TreeNodesModel>
</root>
