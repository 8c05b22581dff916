<?xml version="1.0" encoding="UTF-8" ?>
<root BTCPP_format="4" main_tree_to_execute="Plan Path Along Surface">
  <!--//////////-->
  <BehaviorTree
    ID="Plan Path Along Surface"
    _description="Plan and execute a path following a surface"
    _favorite="false"
  >
    <Control ID="Sequence" name="TopLevelSequence">
      <SubTree
        ID="Move to Waypoint"
        _collapsed="true"
        acceleration_scale_factor="1.0"
        controller_action_server="/joint_trajectory_admittance_controller/follow_joint_trajectory"
        controller_names="joint_trajectory_admittance_controller"
        joint_group_name="manipulator"
        link_padding="0.0"
        seed="0"
        velocity_scale_factor="1.0"
        waypoint_name="View bowls"
      />
      <!--Get a point cloud and crop it to the area of interest-->
      <Action
        ID="GetPointCloud"
        topic_name="/scene_camera/points"
        message_out="{point_cloud}"
        publisher_timeout_sec="5.000000"
        message_timeout_sec="5.000000"
      />
      <Action
        ID="TransformPointCloudFrame"
        input_cloud="{point_cloud}"
        output_cloud="{point_cloud}"
        target_frame="world"
      />
      <Action
        ID="CreatePoseStamped"
        reference_frame="world"
        pose_stamped="{roi_frame}"
        position_xyz="0.6;0.2;0.9"
        orientation_xyzw="0.707; 0.000; 0.000; 0.707"
      />
      <Action
        ID="CropPointsInBox"
        crop_box_centroid_pose="{roi_frame}"
        point_cloud="{point_cloud}"
        point_cloud_cropped="{point_cloud}"
        crop_box_size="0.4;0.2;0.1"
      />
      <Action
        ID="SendPointCloudToUI"
        pcd_topic="/pcd_pointcloud_captures"
        point_cloud="{point_cloud}"
      />
      <!--Get the centroid of the cropped point cloud and use it to get a vertical contour-->
      <Action
        ID="GetCentroidFromPointCloud"
        output_pose="{centroid}"
        point_cloud="{point_cloud}"
      />
      <Action
        ID="TransformPose"
        input_pose="{centroid}"
        output_pose="{centroid}"
        quaternion_xyzw="0.707; 0.000; 0.000; 0.707"
      />
      <Action
        ID="VisualizePose"
        marker_lifetime="0.000000"
        marker_name="centroid"
        marker_size="0.01000"
        pose="{centroid}"
      />
      <Action
        ID="GetContourFromPointCloudSlice"
        contour_path="{contour_path}"
        max_pose_spacing="0.020000"
        hull_alpha="-1.000000"
        input_cloud="{point_cloud}"
        slice_distance_from_plane="0.100000"
        slice_plane="{centroid}"
        contour_crop_angle_span="3.18"
        contour_crop_angle_start="1.57"
      />
      <Action
        ID="VisualizePath"
        marker_lifetime="0.000000"
        marker_name="path"
        path="{contour_path}"
        pose_marker_size="0.04000"
        show_poses="true"
      />
      <!--Setup an MTC task to find a way to move along the contour-->
      <Action
        ID="GetElementOfVector"
        element="{first_pose}"
        index="0"
        vector_in="{contour_path}"
      />
      <Action
        ID="TransformPose"
        input_pose="{first_pose}"
        output_pose="{first_pose}"
        translation_xyz="0;0;-0.12"
      />
      <Control ID="Sequence">
        <Action ID="ResetVector" vector="{ik_targets}" />
        <Action
          ID="PushBackVector"
          input_vector="{ik_targets}"
          element="{first_pose}"
          output_vector="{ik_targets}"
        />
        <Action
          ID="InitializeMTCTask"
          task="{mtc_task}"
          task_id="planning_task"
          timeout="-1.000000"
        />
        <Action ID="SetupMTCCurrentState" task="{mtc_task}" />
        <Action
          ID="SetupMTCConnectWithProRRT"
          acceleration_scale_factor="1.000000"
          link_padding="0.000000"
          max_iterations="5000"
          planning_group_name="manipulator"
          seed="0"
          task="{mtc_task}"
          trajectory_sampling_rate="100"
          velocity_scale_factor="1.000000"
        />
        <Action
          ID="SetupMTCBatchPoseIK"
          end_effector_group="fanuc_ee"
          end_effector_link="grasp_link"
          ik_group="manipulator"
          ik_timeout_s="1"
          max_ik_solutions="1000"
          monitored_stage="current state"
          target_poses="{ik_targets}"
          task="{mtc_task}"
        />
        <Action
          ID="SetupMTCPathIK"
          ignore_environment_collisions="false"
          planning_group_name="manipulator"
          task="{mtc_task}"
          path="{contour_path}"
          tip_offset="0;0;0.1;0.0;0.0;0.0"
          acceleration_scale_factor="0.100000"
          blending_radius="0.0050000"
          ik_cartesian_space_density="0.010000"
          ik_joint_space_density="0.100000"
          position_only="false"
          trajectory_sampling_rate="100"
          velocity_scale_factor="0.100000"
        />
        <Action ID="PlanMTCTask" solution="{mtc_solution}" task="{mtc_task}" />
        <SubTree
          ID="Execute MTC Solution"
          solution="{mtc_solution}"
          goal_duration_tolerance="-1.0"
        />
      </Control>
    </Control>
  </BehaviorTree>
  <TreeNodesModel>
    <SubTree ID="Plan Path Along Surface">
      <MetadataFields>
        <Metadata runnable="true" />
        <Metadata subcategory="Motion - Planning" />
      </MetadataFields>
    </SubTree>
  </TreeNodesModel>
</root>
