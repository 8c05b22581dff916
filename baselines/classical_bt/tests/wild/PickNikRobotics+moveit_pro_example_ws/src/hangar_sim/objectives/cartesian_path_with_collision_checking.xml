<root
  BTCPP_format="4"
  main_tree_to_execute="Cartesian Path with Collision Checking"
>
  <!--//////////-->
  <BehaviorTree
    ID="Cartesian Path with Collision Checking"
    _description="An example of planning and executing a straight line path with base and arm motion"
    _favorite="false"
  >
    <Control ID="Sequence" name="TopLevelSequence">
      <SubTree
        ID="Move to Waypoint (JTC)"
        _collapsed="true"
        acceleration_scale_factor="1.0"
        controller_action_server="/joint_trajectory_controller/follow_joint_trajectory"
        controller_names="joint_trajectory_controller"
        joint_group_name="manipulator"
        link_padding="0.0"
        velocity_scale_factor="1.0"
        waypoint_name="Look at Plane"
      />
      <Action
        ID="CreatePoseStamped"
        reference_frame="grasp_link"
        pose_stamped="{pose_stamped}"
        orientation_xyzw="0;0;0;1"
        position_xyz="0;0;5"
      />
      <Action
        ID="VisualizePose"
        marker_lifetime="0.000000"
        marker_name="pose"
        marker_size="0.100000"
        pose="{pose_stamped}"
      />
      <Action ID="ResetVector" vector="{pose_stamped_vector}" />
      <Action
        ID="PushBackVector"
        input_vector="{pose_stamped_vector}"
        element="{pose_stamped}"
        output_vector="{pose_stamped_vector}"
      />
      <Action
        ID="PlanCartesianPath"
        blending_radius="0.020000"
        debug_solution="{debug_solution}"
        ik_cartesian_space_density="0.010000"
        ik_joint_space_density="0.100000"
        joint_trajectory_msg="{joint_trajectory_msg}"
        path="{pose_stamped_vector}"
        planning_group_name="manipulator"
        position_only="true"
        tip_links="grasp_link"
        trajectory_timing="[{mode: time_optimal}]"
      />
      <Action
        ID="GetCurrentPlanningScene"
        planning_scene_msg="{planning_scene}"
      />
      <Control ID="Fallback">
        <Action
          ID="ValidateTrajectory"
          cartesian_space_step="0.020000"
          debug_solution="{debug_solution}"
          joint_space_step="0.100000"
          joint_trajectory_msg="{joint_trajectory_msg}"
          planning_group_name="manipulator"
          planning_scene_msg="{planning_scene}"
        />
        <Action ID="WaitForMTCSolutionApproval" solution="{debug_solution}" />
      </Control>
    </Control>
  </BehaviorTree>
  <TreeNodesModel>
    <SubTree ID="Cartesian Path with Collision Checking">
      <MetadataFields>
        <Metadata subcategory="Training Examples" />
        <Metadata runnable="true" />
      </MetadataFields>
      <MetadataFields>
        <Metadata subcategory="Training Examples" />
        <Metadata runnable="true" />
      </MetadataFields>
    </SubTree>
  </TreeNodesModel>
</root>
