<?xml version="1.0" encoding="UTF-8" ?>
<root
  BTCPP_format="4"
  main_tree_to_execute="Move Boxes to Loading Zone Start from Waypoint"
>
  <!--//////////-->
  <BehaviorTree
    ID="Move Boxes to Loading Zone Start from Waypoint"
    _description="Move boxes to loading zone from waypoint"
    waypoint_name="View Boxes"
    place_pose="{place_pose}"
    placed_count="{placed_count}"
    confidence_threshold="{confidence_threshold}"
    text_prompt="{text_prompt}"
    _favorite="false"
  >
    <Control ID="Sequence">
      <!--
        Reset the picked_box output port at the very top so the invariant
        "picked_box reflects what happened on THIS Subtree invocation, not the
        previous one" holds even if a step BEFORE the pick loop (waypoint motion,
        point-cloud capture, image fetch, etc.) fails.
      -->
      <Action ID="Script" code="picked_box := false" />
      <Action
        ID="MoveGripperAction"
        position="0.0"
        timeout="10.000000"
        gripper_command_action_name="/vacuum_gripper/gripper_cmd"
      />
      <SubTree
        ID="Move to Waypoint (JTC)"
        _collapsed="true"
        acceleration_scale_factor="1.0"
        controller_action_server="/joint_trajectory_controller/follow_joint_trajectory"
        controller_names="platform_velocity_controller;joint_trajectory_controller"
        joint_group_name="manipulator"
        link_padding="0.0"
        velocity_scale_factor="1.0"
        waypoint_name="{waypoint_name}"
        seed="0"
      />
      <SubTree ID="Clear Snapshot" _collapsed="false" />
      <Decorator ID="Delay" delay_msec="2000">
        <Action
          ID="GetPointCloud"
          topic_name="/wrist_camera/points"
          message_timeout_sec="5.000000"
          message_out="{point_cloud}"
          publisher_timeout_sec="5.000000"
        />
      </Decorator>
      <Action
        ID="SendPointCloudToUI"
        pcd_topic="/pcd_pointcloud_captures"
        point_cloud="{point_cloud}"
      />
      <Action
        ID="TransformPointCloudFrame"
        input_cloud="{point_cloud}"
        target_frame="world"
        output_cloud="{point_cloud}"
      />
      <Action
        ID="CreatePoseStamped"
        reference_frame="world"
        pose_stamped="{pose_stamped}"
        position_xyz="0;0;2.05"
      />
      <Action
        ID="CropPointsInBox"
        crop_box_centroid_pose="{pose_stamped}"
        point_cloud="{point_cloud}"
        point_cloud_cropped="{point_cloud_cropped}"
        crop_box_size="40;40;4"
      />
      <Action
        ID="UpdatePlanningSceneService"
        point_cloud="{point_cloud_cropped}"
        point_cloud_service="/point_cloud_service"
      />
      <Action
        ID="GetImage"
        message_timeout_sec="5.000000"
        topic_name="/wrist_camera/color"
        message_out="{image}"
        publisher_timeout_sec="5.000000"
      />
      <Action
        ID="GetCameraInfo"
        message_timeout_sec="5.000000"
        topic_name="/wrist_camera/camera_info"
        message_out="{camera_info}"
        publisher_timeout_sec="5.000000"
      />
      <Control ID="Sequence">
        <!--
          SAM3 text-prompt segmentation. Unlike the previous CLIPSeg + SAM2-refine
          chain, SAM3 produces high-quality per-detection masks directly from a text
          prompt, so no point-prompt refinement step is needed. The Behavior returns
          SUCCESS with `mask_count == 0` when nothing is detected, which the
          `_skipIf` below uses to bypass the pick loop and let the Subtree exit
          cleanly with `picked_box=false`.
        -->
        <Action
          ID="GetMasks2DFromExemplar"
          model_package="moveit_pro_sam3"
          encoder_model_path="models/sam3_vision_encoder.onnx"
          decoder_model_path="models/sam3_decoder.onnx"
          geometry_encoder_model_path="models/sam3_geometry_encoder.onnx"
          text_encoder_model_path="models/sam3_text_encoder.onnx"
          confidence_threshold="{confidence_threshold}"
          target_image="{image}"
          text_prompt="{text_prompt}"
          masks2d="{masks2d}"
          mask_count="{mask_count}"
        />
        <!--
          Drop both oversized false positives (SAM3 occasionally returns a
          single mask covering most of the image — e.g., the cart frame, which
          measured ~26,285 px in calibration) and tiny edge-fragment detections
          (~778 px in calibration). Real boxes in this scene measured
          3,949–20,643 px; thresholds sit ~2x outside that range on the low
          end and ~12% inside the cart-vs-largest-real gap on the high end.
          Re-run "Calibrate SAM3 Mask Areas" if the camera, lens, or scale
          changes.
        -->
        <Action
          ID="FilterMasks2DByArea"
          masks="{masks2d}"
          min_area="2000"
          max_area="23000"
          filtered_masks="{masks2d}"
        />
        <Action
          ID="GetSizeOfVector"
          vector_in="{masks2d}"
          vector_size="{mask_count}"
        />
        <Action
          ID="PublishMask2D"
          image="{image}"
          masks="{masks2d}"
          masks_visualization_topic="/masks_visualization"
          opacity="0.500000"
        />
        <!--
          Skip the pick pipeline entirely when SAM3 found nothing — `picked_box`
          stays false from the reset at the top, the Subtree returns SUCCESS,
          and the parent Objective treats it as "scanned and found nothing"
          rather than a real pick error. The Inverter+ForEach+Inverter pattern
          below short-circuits on the first successful pick and silently retries
          on per-mask failure; the Subtree only returns FAILURE if every detected
          object failed to pick. Non-recoverable per-mask faults (e.g. controller
          deactivation, execution abort) are currently indistinguishable from
          recoverable ones (e.g. unreachable IK) inside this loop — see
          PickNikRobotics/moveit_pro#19238 for the follow-up to differentiate.
        -->
        <Decorator ID="Inverter" _skipIf="mask_count == 0">
          <Control ID="Sequence">
            <Action
              ID="GetMasks3DFromMasks2D"
              camera_info="{camera_info}"
              masks2d="{masks2d}"
              point_cloud="{point_cloud_cropped}"
              masks3d="{masks3d}"
            />
            <Decorator
              ID="ForEach"
              vector_in="{masks3d}"
              index="{index}"
              out="{mask3d}"
            >
              <Control ID="Sequence">
                <Action
                  ID="GetPointCloudFromMask3D"
                  mask3d="{mask3d}"
                  point_cloud="{point_cloud_cropped}"
                  point_cloud_fragment="{point_cloud_fragment}"
                />
                <Action
                  ID="SendPointCloudToUI"
                  pcd_topic="/pcd_pointcloud_captures"
                  point_cloud="{point_cloud_fragment}"
                />
              </Control>
            </Decorator>
            <Action
              ID="GetGraspableObjectsFromMasks3D"
              base_frame="world"
              masks3d="{masks3d}"
              minimum_face_area="0.0003"
              plane_inlier_threshold="0.01"
              point_cloud="{point_cloud_cropped}"
              graspable_objects="{graspable_objects}"
              face_separation_threshold="0.2"
            />
            <Decorator
              ID="ForEach"
              vector_in="{graspable_objects}"
              index="{index}"
              out="{graspable_object}"
            >
              <Decorator ID="Inverter">
                <Control ID="Sequence">
                  <!--
                    `grasp_link` sits exactly at the suction-cup tip plane
                    (vacuum_urdf.xacro places it at the collision-mesh tip), so
                    the end-effector-to-TCP offset must be zero: the generated
                    grasp puts the TCP on the box face, and any positive z here
                    holds the cup tips that far above the surface. The previous
                    0.045 offset likely compensated for a low box-top bias in
                    the pre-SAM3 perception chain; SAM3 reads the top surface
                    to within a few millimeters, so with 0.045 the cups hovered
                    45 mm above the box and the vacuum never sealed.

                    Assumptions this zero offset leans on: SAM3's small bias
                    reads the top HIGH (an under-read would command the cups
                    into the surface — the approach is a fixed-distance
                    Cartesian move with no force feedback, absorbed only by
                    cup compliance in sim), and gripper-box contact stays
                    collision-legal because the box lives in the octomap,
                    which SetupMTCSetCollisionRule allows against the gripper.
                    The reference_frame on this pose is inert — the value is
                    consumed as a relative end-effector-to-TCP transform.
                  -->
                  <Action
                    ID="CreatePoseStamped"
                    reference_frame="world"
                    pose_stamped="{ee_to_tcp}"
                    position_xyz="0;0;0"
                    orientation_xyzw="0;0;0;1"
                  />
                  <Action
                    ID="GetCurrentPlanningScene"
                    planning_scene_msg="{planning_scene}"
                  />
                  <Action
                    ID="GenerateVacuumGraspPoses"
                    ee_to_tcp_tf="{ee_to_tcp}"
                    end_effector_group_name="gripper"
                    generate_centroid_grasps="true"
                    grasp_poses="{grasp_poses}"
                    num_orientation_samples="8"
                    padding_dimension="0.01"
                    planning_scene_msg="{planning_scene}"
                    samples_per_plane="2"
                    target_object="{graspable_object}"
                    ui_grasp_link="grasp_link"
                  />
                  <!--
                    Discard the box-yaw component from every generated grasp.

                    `GenerateVacuumGraspPoses` builds each grasp as
                    `R_world_to_object * (face/position/flip/wrist samples)`, so
                    the box's detected yaw rotates every candidate orientation in
                    world frame. SAM3's per-detection yaw is noisy and arbitrary
                    for a rotationally-symmetric brown cube, so letting it
                    rotate the gripper makes the wrist angle drift with
                    detection noise instead of staying consistent across picks.

                    We overwrite each grasp's orientation with a fixed
                    "gripper pointing straight down" quaternion (matching the
                    outer Objective's `place_pose`). The vacuum gripper is
                    rotationally symmetric about its approach axis, so the pick
                    is unaffected. Tradeoff: this collapses the 20 wrist-angle
                    samples to one orientation per (face, position, flip), so
                    candidates that previously succeeded only at a non-trivial
                    wrist angle will now fail IK. The centroid-grasp sample and
                    the bidirectional flip variant remain, which has been
                    sufficient for top-face picks of cubes in hangar_sim.
                  -->
                  <Action
                    ID="ResetPoseStampedVector"
                    vector="{leveled_grasp_poses}"
                  />
                  <Decorator
                    ID="ForEach"
                    vector_in="{grasp_poses}"
                    index="{grasp_index}"
                    out="{grasp_pose}"
                  >
                    <Control ID="Sequence">
                      <Action
                        ID="OverridePoseOrientation"
                        input_pose="{grasp_pose}"
                        orientation_xyzw="0;1.0;0;0"
                        output_pose="{leveled_grasp_pose}"
                      />
                      <Action
                        ID="AddPoseStampedToVector"
                        input="{leveled_grasp_pose}"
                        vector="{leveled_grasp_poses}"
                      />
                    </Control>
                  </Decorator>
                  <Action
                    ID="InitializeMTCTask"
                    task="{task}"
                    task_id=""
                    timeout="-1.000000"
                  />
                  <Action ID="SetupMTCCurrentState" task="{task}" />
                  <Action
                    ID="SetupMTCSetCollisionRule"
                    allow_collision="true"
                    name_a="gripper"
                    name_b="&lt;octomap&gt;"
                    task="{task}"
                  />
                  <Action
                    ID="SetupMTCConnectWithProRRT"
                    acceleration_scale_factor="1.000000"
                    link_padding="0.000000"
                    max_iterations="5000"
                    planning_group_name="manipulator"
                    seed="0"
                    task="{task}"
                    trajectory_sampling_rate="100"
                    velocity_scale_factor="1.000000"
                  />
                  <Action
                    ID="SetupMTCMoveAlongFrameAxis"
                    acceleration_scale="1.000000"
                    axis_frame="grasp_link"
                    axis_x="0.000000"
                    axis_y="0.000000"
                    axis_z="1.000000"
                    hand_frame="grasp_link"
                    ignore_environment_collisions="false"
                    max_distance="0.2"
                    min_distance="0.05"
                    planning_group_name="manipulator"
                    task="{task}"
                    velocity_scale="1.000000"
                  />
                  <Action
                    ID="SetupMTCBatchPoseIK"
                    end_effector_group="moveit_ee"
                    end_effector_link="grasp_link"
                    ik_group="manipulator"
                    ik_timeout_s="0.01"
                    max_ik_solutions="8"
                    monitored_stage="allow collision (gripper, &lt;octomap&gt;)"
                    target_poses="{leveled_grasp_poses}"
                    task="{task}"
                  />
                  <Control ID="Parallel" success_count="2" failure_count="1">
                    <Control ID="Sequence">
                      <Action
                        ID="PlanMTCTask"
                        solution="{solution}"
                        task="{task}"
                      />
                      <SubTree
                        ID="Execute MTC Solution (JTC)"
                        solution="{solution}"
                        goal_duration_tolerance="-1.0"
                      />
                    </Control>
                    <Control ID="Sequence" name="TopLevelSequence">
                      <Action
                        ID="LoadPointCloudFromFile"
                        color="0;255;0"
                        file_path="box.stl"
                        point_cloud="{box_mesh}"
                        frame_id="world"
                        num_sampled_points="50000"
                        scale="1.000000"
                      />
                      <Action
                        ID="GetCentroidFromPointCloud"
                        point_cloud="{point_cloud_fragment}"
                        output_pose="{point_cloud_fragment_center}"
                      />
                      <Action
                        ID="TransformPointCloud"
                        input_cloud="{box_mesh}"
                        transform_pose="{point_cloud_fragment_center}"
                        output_cloud="{box_mesh}"
                      />
                      <Action
                        ID="RegisterPointClouds"
                        target_point_cloud="{point_cloud_fragment}"
                        target_pose_in_base_frame="{target_pose}"
                        base_point_cloud="{box_mesh}"
                        max_correspondence_distance="0.05"
                        max_iterations="40"
                      />
                      <Action
                        ID="TransformPointCloud"
                        input_cloud="{box_mesh}"
                        transform_pose="{target_pose}"
                        output_cloud="{icp_cloud}"
                      />
                      <Action
                        ID="TransformPointCloudFrame"
                        input_cloud="{icp_cloud}"
                        output_cloud="{icp_cloud}"
                        target_frame="world"
                      />
                      <Action
                        ID="SendPointCloudToUI"
                        pcd_topic="/pcd_pointcloud_captures"
                        point_cloud="{icp_cloud}"
                      />
                    </Control>
                  </Control>
                  <Action
                    ID="MoveGripperAction"
                    timeout="10.000000"
                    gripper_command_action_name="/vacuum_gripper/gripper_cmd"
                    position="1.0"
                  />
                  <!--Lift the box straight up ~10 cm right after grasping to clear the surface before
                      transiting, so it does not drag along the ground. grasp_link points straight down at
                      the grasp, so a grasp_link-relative -Z move is world +Z (up); mirrors the standard
                      pick retreat (retract_xyz default 0;0;-0.1).-->
                  <Action
                    ID="CreatePoseStamped"
                    reference_frame="grasp_link"
                    pose_stamped="{lift_pose}"
                    position_xyz="0;0;-0.1"
                  />
                  <Action ID="ResetPoseStampedVector" vector="{lift_path}" />
                  <Action
                    ID="PushBackVector"
                    input_vector="{lift_path}"
                    element="{lift_pose}"
                    output_vector="{lift_path}"
                  />
                  <Action
                    ID="PlanCartesianPath"
                    acceleration_scale_factor="1.000000"
                    blending_radius="0.020000"
                    ik_cartesian_space_density="0.010000"
                    ik_joint_space_density="0.100000"
                    joint_trajectory_msg="{joint_trajectory_msg}"
                    path="{lift_path}"
                    planning_group_name="manipulator"
                    position_only="false"
                    tip_links="grasp_link"
                    trajectory_sampling_rate="100"
                    velocity_scale_factor="1.000000"
                  />
                  <!--Execute the lift on the JTC pipeline. ExecuteTrajectory defaults to the JTAC
                      (admittance) controller, which hangar_sim does not run; this objective uses
                      joint_trajectory_controller everywhere, so target it explicitly or the lift fails
                      with "action server not available" and the cycle stalls.-->
                  <Action
                    ID="ExecuteTrajectory"
                    execution_pipeline="jtc"
                    controller_action_name="/joint_trajectory_controller/follow_joint_trajectory"
                    joint_trajectory_msg="{joint_trajectory_msg}"
                  />
                  <SubTree
                    ID="Move to Pose No Preview"
                    _collapsed="true"
                    target_pose="{place_pose}"
                  />
                  <Action
                    ID="MoveGripperAction"
                    position="0.0"
                    timeout="10.000000"
                    gripper_command_action_name="/vacuum_gripper/gripper_cmd"
                  />
                  <!--Box released at the loading zone: drop a persistent collision obstacle at the place
                      pose (floor height) under a unique id so the whole-body base plans around every
                      already-placed box instead of driving over them (#19973).-->
                  <Action
                    ID="Script"
                    code="placed_box_id := 'placed_box_' .. placed_count"
                  />
                  <!--Drop the obstacle pose from the place-pose hover height (z=0.5) down to the
                      floor where the released box actually rests. TransformPose applies the offset in
                      place_pose's body frame; place_pose points straight down (180 deg about Y), so a
                      local +0.4 z maps to world -0.4 z, leaving x/y unchanged. Output to a separate
                      pose so the parent's place motion still targets the original place_pose.-->
                  <Action
                    ID="TransformPose"
                    input_pose="{place_pose}"
                    output_pose="{placed_box_pose}"
                    translation_xyz="0;0;0.4"
                  />
                  <Action
                    ID="AddCollisionMesh"
                    object_id="{placed_box_id}"
                    mesh_file_path="package://hangar_sim/objectives/box.stl"
                    pose="{placed_box_pose}"
                    scale="1;1;1"
                    overwrite="true"
                  />
                  <Action ID="Script" code="placed_count := placed_count + 1" />
                  <!--
                      A full pick+place cycle completed. The parent Objective reads
                      picked_box to decide whether to continue the outer loop or exit
                      cleanly when both view waypoints stop yielding picks.
                    -->
                  <Action ID="Script" code="picked_box := true" />
                </Control>
              </Decorator>
            </Decorator>
          </Control>
        </Decorator>
      </Control>
    </Control>
  </BehaviorTree>
  <TreeNodesModel>
    <SubTree ID="Move Boxes to Loading Zone Start from Waypoint">
      <MetadataFields>
        <Metadata runnable="false" />
        <Metadata subcategory="Application - Advanced Examples" />
      </MetadataFields>
      <input_port
        name="confidence_threshold"
        default="{confidence_threshold}"
      />
      <output_port name="picked_box" default="{picked_box}" />
      <input_port name="place_pose" default="{place_pose}" />
      <inout_port name="placed_count" default="0" />
      <input_port name="text_prompt" default="{text_prompt}" />
      <input_port name="waypoint_name" default="View Boxes" />
    </SubTree>
  </TreeNodesModel>
</root>
