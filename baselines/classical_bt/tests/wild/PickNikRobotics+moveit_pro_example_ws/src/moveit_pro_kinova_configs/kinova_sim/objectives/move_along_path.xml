<?xml version="1.0" encoding="utf-8" ?>
<root BTCPP_format="4" main_tree_to_execute="Move Along Path">
  <!--//////////-->
  <BehaviorTree
    ID="Move Along Path"
    _description="Moves the robot tip on a rectangular path."
    _favorite="true"
    _hardcoded="false"
  >
    <Control ID="Sequence" name="TopLevelSequence">
      <SubTree
        ID="Move to Waypoint"
        _collapsed="false"
        waypoint_name="View Satellite"
      />
      <Control ID="Sequence">
        <Action
          ID="SwitchController"
          activate_controllers="joint_trajectory_admittance_controller"
        />
        <Action
          ID="CreatePoseStamped"
          reference_frame="base_link"
          position_xyz="0.3;0.1;0.5"
          orientation_xyzw="0.707;0.707;0.0;.0.0"
          pose_stamped="{pose_stamped}"
        />
        <Action ID="ResetVector" vector="{pose_stamped_vector}" />
        <Action
          ID="PushBackVector"
          input_vector="{pose_stamped_vector}"
          element="{pose_stamped}"
          output_vector="{pose_stamped_vector}"
        />
        <Action
          ID="CreatePoseStamped"
          reference_frame="base_link"
          position_xyz="0.5;0.1;0.5"
          orientation_xyzw="0.707;0.707;0.0;.0.0"
          pose_stamped="{pose_stamped}"
        />
        <Action
          ID="PushBackVector"
          input_vector="{pose_stamped_vector}"
          element="{pose_stamped}"
          output_vector="{pose_stamped_vector}"
        />
        <Action
          ID="CreatePoseStamped"
          reference_frame="base_link"
          position_xyz="0.5;-0.1;0.5"
          orientation_xyzw="0.707;0.707;0.0;.0.0"
          pose_stamped="{pose_stamped}"
        />
        <Action
          ID="PushBackVector"
          input_vector="{pose_stamped_vector}"
          element="{pose_stamped}"
          output_vector="{pose_stamped_vector}"
        />
        <Action
          ID="CreatePoseStamped"
          reference_frame="base_link"
          position_xyz="0.3;-0.1;0.5"
          orientation_xyzw="0.707;0.707;0.0;.0.0"
          pose_stamped="{pose_stamped}"
        />
        <Action
          ID="PushBackVector"
          input_vector="{pose_stamped_vector}"
          element="{pose_stamped}"
          output_vector="{pose_stamped_vector}"
        />
      </Control>
      <Decorator ID="KeepRunningUntilFailure">
        <Control ID="Sequence">
          <Action
            ID="PlanCartesianPath"
            path="{pose_stamped_vector}"
            planning_group_name="manipulator"
            tip_links="end_effector_link"
            tip_offset="0.0;0.0;0.0;0.0;0.0;0.0"
            position_only="false"
            blending_radius="0.02"
            trajectory_timing="[{mode: time_optimal, velocity_scale_factor: 0.5, acceleration_scale_factor: 0.5}]"
            joint_trajectory_msg="{joint_trajectory_msg}"
            debug_solution="{debug_solution}"
            ik_cartesian_space_density="0.010000"
            ik_joint_space_density="0.100000"
          />
          <Action
            ID="GetCurrentPlanningScene"
            planning_scene_msg="{planning_scene_msg}"
          />
          <Action
            ID="ValidateTrajectory"
            planning_scene_msg="{planning_scene_msg}"
            planning_group_name="manipulator"
            joint_trajectory_msg="{joint_trajectory_msg}"
            joint_space_step="0.05"
            cartesian_space_step="0.02"
            debug_solution="{debug_solution}"
          />
          <Action ID="ExecuteTrajectory" />
        </Control>
      </Decorator>
    </Control>
  </BehaviorTree>
  <TreeNodesModel>
    <SubTree ID="Move Along Path">
      <MetadataFields>
        <Metadata subcategory="Application - Basic Examples" />
      </MetadataFields>
    </SubTree>
  </TreeNodesModel>
</root>
