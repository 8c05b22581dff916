<?xml version="1.0" encoding="UTF-8" ?>
<root BTCPP_format="4" main_tree_to_execute="Reachability Analysis for mesh">
  <!--//////////-->
  <BehaviorTree
    ID="Reachability Analysis for mesh"
    _description="Given a starting waypoint and mesh in the URDF, attempt to move to an approach and target pose for each mesh normal."
    controller_action_server="{controller_action_server}"
    controller_name="{controller_name}"
    execute_trajectories="true"
    mesh_link_name="{mesh_link_name}"
    planning_group_name="{planning_group_name}"
    starting_waypoint="{starting_waypoint}"
    tip_link="{tip_link}"
    tip_offset="0;0;0;0;0;0"
  >
    <Control ID="Sequence">
      <Control ID="Sequence" name="Move to starting waypoint">
        <Action
          ID="RetrieveWaypoint"
          joint_group_name="{joint_group_name}"
          waypoint_joint_state="{starting_joint_state}"
          waypoint_name="{starting_waypoint}"
        />
        <SubTree
          ID="Move to Joint State"
          _collapsed="false"
          target_joint_state="{starting_joint_state}"
          controller_action_server="{controller_action_server}"
          controller_names="{controller_names}"
          joint_group_name="{joint_group_name}"
        />
      </Control>
      <Control ID="Sequence" name="Make vector of place poses to plan to">
        <Action
          ID="CreatePoseStamped"
          reference_frame="tool0"
          pose_stamped="{tool_pose}"
          orientation_xyzw="0;0;0;1"
          position_xyz="0;0;0"
        />
        <Action
          ID="VisualizePose"
          marker_name="tool_pose"
          pose="{tool_pose}"
          marker_lifetime="0.000000"
          marker_size="0.200000"
        />
        <Action
          ID="GetMeshNormalPoses"
          discretization_step_size="0.050000"
          mesh_normal_poses="{mesh_normal_poses}"
          link_name="{mesh_link_name}"
        />
        <Action
          ID="ResetPoseStampedVector"
          vector="{mesh_normal_poses_reoriented}"
        />
        <Decorator
          ID="ForEach"
          vector_in="{mesh_normal_poses}"
          out="{target_pose}"
          index="{index}"
        >
          <Control
            ID="Sequence"
            name="Reorient normal to our grasp planning convention"
          >
            <Action
              ID="TransformPose"
              input_pose="{target_pose}"
              output_pose="{output_pose}"
              quaternion_xyzw="0.7071;0;0.7071;0"
              translation_xyz="0;0;0"
            />
            <Action
              ID="PushBackVector"
              input_vector="{mesh_normal_poses_reoriented}"
              element="{output_pose}"
              output_vector="{mesh_normal_poses_reoriented}"
            />
          </Control>
        </Decorator>
      </Control>
      <Control
        ID="Sequence"
        name="Plan to each place pose from an approach pose"
      >
        <Decorator
          ID="ForEach"
          vector_in="{mesh_normal_poses_reoriented}"
          out="{target_pose}"
          index="{index}"
        >
          <Control ID="Sequence">
            <Action
              ID="TransformPose"
              input_pose="{target_pose}"
              output_pose="{approach_pose}"
              quaternion_xyzw="0;0;0;1"
              translation_xyz="{approach_translation}"
            />
            <SubTree
              ID="Plan And Execute With Orientation Samples"
              _collapsed="true"
              starting_joint_state="{starting_joint_state}"
              approach_pose="{approach_pose}"
              approach_distance="{approach_distance}"
              target_pose="{target_pose}"
              joint_group_name="{joint_group_name}"
              controller_names="{controller_names}"
              controller_action_server="{controller_action_server}"
              execute_trajectories="{execute_trajectories}"
              end_effector_joint_group="{end_effector_joint_group}"
              ik_frame="{ik_frame}"
            />
          </Control>
        </Decorator>
      </Control>
    </Control>
  </BehaviorTree>
  <TreeNodesModel>
    <SubTree ID="Reachability Analysis for mesh">
      <MetadataFields>
        <Metadata runnable="false" />
        <Metadata subcategory="Reachability" />
      </MetadataFields>

      <inout_port name="approach_distance" default="{approach_distance}" />
      <inout_port
        name="approach_translation"
        default="{approach_translation}"
      />
      <inout_port
        name="controller_action_server"
        default="{controller_action_server}"
      />
      <inout_port name="controller_names" default="{controller_names}" />
      <inout_port
        name="end_effector_joint_group"
        default="{end_effector_joint_group}"
      />
      <inout_port
        name="execute_trajectories"
        default="{execute_trajectories}"
      />
      <inout_port name="ik_frame" default="{ik_frame}" />
      <inout_port name="joint_group_name" default="{joint_group_name}" />
      <inout_port name="orientation_constraint" default="[]" />
      <inout_port name="mesh_link_name" default="{mesh_link_name}" />
      <inout_port name="position_only_ik" default="{position_only_ik}" />
      <inout_port name="starting_waypoint" default="{starting_waypoint}" />
    </SubTree>
  </TreeNodesModel>
</root>
