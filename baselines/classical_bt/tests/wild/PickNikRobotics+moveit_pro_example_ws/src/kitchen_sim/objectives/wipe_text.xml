<?xml version="1.0" encoding="UTF-8" ?>
<root BTCPP_format="4" main_tree_to_execute="Wipe Text">
  <!--//////////-->
  <BehaviorTree
    ID="Wipe Text"
    _description="Generate a Coverage Path and follow it to wipe the surface in a given position."
    _favorite="false"
  >
    <Control ID="Sequence" name="TopLevelSequence">
      <Action
        ID="GenerateCoveragePath"
        vector_of_poses="{pose_stamped_vector}"
        bottom_right_corner="{bottom_right_corner}"
        height="0.3"
        stride_distance="0.05"
        width="0.5"
      />
      <Action
        ID="VisualizePath"
        marker_lifetime="0.000000"
        path="{pose_stamped_vector}"
        marker_name="path"
        pose_marker_size="0.100000"
        show_poses="false"
      />
      <Action
        ID="PlanCartesianPath"
        blending_radius="0.000005"
        debug_solution="{debug_solution}"
        ik_cartesian_space_density="0.010000"
        ik_joint_space_density="0.05"
        joint_trajectory_msg="{joint_trajectory_msg}"
        path="{pose_stamped_vector}"
        planning_group_name="manipulator"
        position_only="true"
        trajectory_timing="[{mode: time_optimal, acceleration_scale_factor: 0.05}]"
      />
      <Action ID="ExecuteTrajectory" />
    </Control>
  </BehaviorTree>
  <TreeNodesModel>
    <SubTree ID="Wipe Text">
      <MetadataFields>
        <Metadata runnable="false" />
        <Metadata subcategory="Motion - Execute" />
      </MetadataFields>
      <inout_port name="bottom_right_corner" default="{pose_stamped}" />
    </SubTree>
  </TreeNodesModel>
</root>
