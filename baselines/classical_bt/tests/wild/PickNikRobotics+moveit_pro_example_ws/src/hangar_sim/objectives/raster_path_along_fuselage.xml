<?xml version="1.0" encoding="UTF-8" ?>
<root BTCPP_format="4" main_tree_to_execute="Raster Path Along Fuselage">
  <!--
    KNOWN LIMITATION — NEEDS PLANNER TUNING.

    This Objective stitches three stacked fuselage contours into ONE boustrophedon
    path and tries to plan it with a single PlanCartesianPath. On hangar_sim that
    single plan does not return in a reasonable time (>8 min for ~116 waypoints,
    versus ~2 s for a single 53-waypoint contour). The blow-up comes from the
    whole-body "manipulator" group's base redundancy combined with the orientation
    discontinuities at the seams between stacked contours.

    For a working multi-pass sweep today, use the `Plan Path Along Surface 3 Passes`
    Objective, which plans and executes each contour separately (fast, reliable),
    chaining each pass from the previous contour's endpoint (no return to
    "Look at Plane" between passes).

    To make this single-path version tractable, options to explore: plan with an
    arm-only group instead of the whole-body group, coarsen the path
    (max_pose_spacing / ik_cartesian_space_density), increase blending_radius so the
    planner does not have to hit every pose exactly, or split the execute per row.
  -->
  <BehaviorTree
    ID="Raster Path Along Fuselage"
    _description="Build a single 2D raster coverage path over the airplane fuselage. Captures one wrist-camera point cloud, then slices it at three stacked heights (the same crop/centroid/contour approach as Plan Path Along Surface), reverses the middle contour, and stitches all three into one boustrophedon Cartesian path. NOTE: the single stitched PlanCartesianPath is currently intractable on hangar_sim - see the Plan Path Along Surface 3 Passes Objective for a working multi-pass sweep, and the header comment for tuning options."
    _favorite="false"
  >
    <Control ID="Sequence" name="TopLevelSequence">
      <SubTree
        ID="Move to Waypoint (JTC)"
        _collapsed="true"
        acceleration_scale_factor="1.0"
        controller_names="joint_trajectory_controller"
        joint_group_name="manipulator"
        link_padding="0.0"
        seed="0"
        velocity_scale_factor="1.0"
        waypoint_name="Look at Plane"
      />
      <!--Capture one point cloud, lift to world frame. All three slices reuse it.-->
      <Action
        ID="GetPointCloud"
        topic_name="/wrist_camera/points"
        message_out="{full_cloud}"
        publisher_timeout_sec="5.000000"
        message_timeout_sec="5.000000"
      />
      <Action
        ID="TransformPointCloudFrame"
        input_cloud="{full_cloud}"
        output_cloud="{full_cloud}"
        target_frame="world"
      />
      <Action ID="ResetPoseStampedVector" vector="{raster_path}" />
      <!--===== Row 1: top, z = 1.7, left-to-right =====-->
      <Action
        ID="CreatePoseStamped"
        reference_frame="world"
        pose_stamped="{roi_1}"
        position_xyz="0;12;1.7"
      />
      <Action
        ID="CropPointsInBox"
        crop_box_centroid_pose="{roi_1}"
        point_cloud="{full_cloud}"
        point_cloud_cropped="{crop_1}"
        crop_box_size="5;15;0.2"
      />
      <Action
        ID="GetCentroidFromPointCloud"
        output_pose="{centroid_1}"
        point_cloud="{crop_1}"
      />
      <Action
        ID="GetContourFromPointCloudSlice"
        contour_path="{contour_1}"
        max_pose_spacing="0.200000"
        hull_alpha="-1.000000"
        input_cloud="{crop_1}"
        slice_distance_from_plane="0.100000"
        slice_plane="{centroid_1}"
        contour_crop_angle_span="3.2"
        contour_crop_angle_start="1.58"
      />
      <Decorator ID="ForEach" index="{i1}" out="{p1}" vector_in="{contour_1}">
        <Action
          ID="PushBackVector"
          input_vector="{raster_path}"
          element="{p1}"
          output_vector="{raster_path}"
        />
      </Decorator>
      <!--===== Row 2: middle, z = 1.55, reversed for a lawn-mower turn =====-->
      <Action
        ID="CreatePoseStamped"
        reference_frame="world"
        pose_stamped="{roi_2}"
        position_xyz="0;12;1.55"
      />
      <Action
        ID="CropPointsInBox"
        crop_box_centroid_pose="{roi_2}"
        point_cloud="{full_cloud}"
        point_cloud_cropped="{crop_2}"
        crop_box_size="5;15;0.2"
      />
      <Action
        ID="GetCentroidFromPointCloud"
        output_pose="{centroid_2}"
        point_cloud="{crop_2}"
      />
      <Action
        ID="GetContourFromPointCloudSlice"
        contour_path="{contour_2}"
        max_pose_spacing="0.200000"
        hull_alpha="-1.000000"
        input_cloud="{crop_2}"
        slice_distance_from_plane="0.100000"
        slice_plane="{centroid_2}"
        contour_crop_angle_span="3.2"
        contour_crop_angle_start="1.58"
      />
      <Action
        ID="ReversePoseStampedVector"
        input_vector="{contour_2}"
        output_vector="{contour_2}"
      />
      <Decorator ID="ForEach" index="{i2}" out="{p2}" vector_in="{contour_2}">
        <Action
          ID="PushBackVector"
          input_vector="{raster_path}"
          element="{p2}"
          output_vector="{raster_path}"
        />
      </Decorator>
      <!--===== Row 3: bottom, z = 1.4, left-to-right =====-->
      <Action
        ID="CreatePoseStamped"
        reference_frame="world"
        pose_stamped="{roi_3}"
        position_xyz="0;12;1.4"
      />
      <Action
        ID="CropPointsInBox"
        crop_box_centroid_pose="{roi_3}"
        point_cloud="{full_cloud}"
        point_cloud_cropped="{crop_3}"
        crop_box_size="5;15;0.2"
      />
      <Action
        ID="GetCentroidFromPointCloud"
        output_pose="{centroid_3}"
        point_cloud="{crop_3}"
      />
      <Action
        ID="GetContourFromPointCloudSlice"
        contour_path="{contour_3}"
        max_pose_spacing="0.200000"
        hull_alpha="-1.000000"
        input_cloud="{crop_3}"
        slice_distance_from_plane="0.100000"
        slice_plane="{centroid_3}"
        contour_crop_angle_span="3.2"
        contour_crop_angle_start="1.58"
      />
      <Decorator ID="ForEach" index="{i3}" out="{p3}" vector_in="{contour_3}">
        <Action
          ID="PushBackVector"
          input_vector="{raster_path}"
          element="{p3}"
          output_vector="{raster_path}"
        />
      </Decorator>
      <!--Visualize and execute the stitched raster as a single Cartesian motion.-->
      <Action
        ID="VisualizePath"
        marker_lifetime="0.000000"
        marker_name="raster"
        path="{raster_path}"
        pose_marker_size="0.050000"
        show_poses="true"
      />
      <Action
        ID="PlanCartesianPath"
        blending_radius="0.0050000"
        ik_cartesian_space_density="0.010000"
        ik_joint_space_density="0.100000"
        joint_trajectory_msg="{joint_trajectory_msg}"
        path="{raster_path}"
        planning_group_name="manipulator"
        position_only="true"
        trajectory_timing="[{mode: time_optimal}]"
        tip_offset="0;0;0.1;0;0;0"
        debug_solution="{debug_solution}"
      />
      <Action
        ID="ExecuteTrajectory"
        execution_pipeline="jtc"
        controller_action_name="/joint_trajectory_controller/follow_joint_trajectory"
      />
    </Control>
  </BehaviorTree>
  <TreeNodesModel>
    <SubTree ID="Raster Path Along Fuselage">
      <MetadataFields>
        <!-- Not runnable: the single-path plan can hang (see KNOWN LIMITATION header).
             Use `Plan Path Along Surface 3 Passes` for a working sweep. -->
        <Metadata runnable="false" />
        <Metadata subcategory="Training Examples" />
      </MetadataFields>
    </SubTree>
  </TreeNodesModel>
</root>
