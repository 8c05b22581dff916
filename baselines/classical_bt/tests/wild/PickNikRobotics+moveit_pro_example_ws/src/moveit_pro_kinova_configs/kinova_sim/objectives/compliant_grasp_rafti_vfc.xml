<?xml version="1.0" encoding="UTF-8" ?>
<root BTCPP_format="4" main_tree_to_execute="Compliant Grasp RAFTI VFC">
  <!--//////////-->
  <BehaviorTree
    ID="Compliant Grasp RAFTI VFC"
    _description="Grasp RAFTI with admittance."
    _favorite="true"
    _hardcoded="false"
  >
    <Control ID="Sequence" name="TopLevelSequence">
      <Action ID="ClearSnapshot" />
      <SubTree ID="Open Gripper" _collapsed="true" />
      <SubTree ID="Move to Waypoint" waypoint_name="View Satellite" />
      <SubTree ID="Take Snapshot" _collapsed="false" />
      <SubTree
        ID="Sample April Tag"
        _collapsed="false"
        num_samples="1"
        tag_id="5"
        max_distance="0.02"
        max_rotation="0.2"
        avg_pose="{tag_pose}"
      />
      <Action
        ID="TransformPoseFrame"
        input_pose="{tag_pose}"
        target_frame_id="world"
        output_pose="{tag_pose_world}"
      />
      <Control ID="Fallback">
        <Decorator ID="Timeout" msec="1000">
          <Action
            ID="PublishTF"
            pose="{tag_pose_world}"
            child_frame_id="tag_frame"
            publish_rate="5"
          />
        </Decorator>
        <Decorator ID="Timeout" msec="1000">
          <Control ID="Sequence">
            <Action
              ID="TransformPose"
              input_pose="{tag_pose_world}"
              translation_xyz="0.104533 ;-0.104463;-0.132927"
              quaternion_xyzw="0.0;0.0;1.0;0.0"
              output_pose="{object_pose_stamped_estimate}"
            />
            <Action
              ID="PublishTF"
              pose="{object_pose_stamped_estimate}"
              child_frame_id="object_frame"
              publish_rate="5"
            />
          </Control>
        </Decorator>
        <Control ID="Sequence">
          <Action
            ID="LoadPointCloudFromFile"
            file_path="descriptions/miscellaneous/mock_satellite.stl"
            package_name="picknik_accessories"
            frame_id="object_frame"
            num_sampled_points="3000"
            random_seed="1234"
            point_cloud="{model_point_cloud}"
            scale="1.0"
            color="255;150;0"
          />
          <Control ID="Fallback">
            <Decorator ID="Timeout" msec="1000">
              <Action
                ID="PublishTF"
                pose="{object_pose_stamped_estimate}"
                child_frame_id="object_frame"
                publish_rate="5"
              />
            </Decorator>
            <Action ID="AlwaysSuccess" />
          </Control>
          <Action
            ID="TransformPointCloudFrame"
            input_cloud="{model_point_cloud}"
            target_frame="world"
            output_cloud="{model_point_cloud}"
          />
          <Action
            ID="GetSyncedImageAndPointCloud"
            point_cloud="{point_cloud}"
            rgb_image="{rgb_image}"
            point_cloud_topic_name="/wrist_camera/points"
            rgb_camera_info_topic_name="/wrist_camera/camera_info"
            rgb_image_topic_name="/wrist_camera/color"
            rgb_camera_info="{rgb_camera_info}"
          />
          <Action
            ID="TransformPointCloudFrame"
            input_cloud="{point_cloud}"
            target_frame="world"
            output_cloud="{point_cloud}"
          />
          <Action
            ID="RegisterPointClouds"
            base_point_cloud="{model_point_cloud}"
            target_point_cloud="{point_cloud}"
            max_iterations="30"
            max_correspondence_distance="0.02"
            target_pose_in_base_frame="{model_to_real_pose}"
          />
          <Action
            ID="TransformPointCloud"
            input_cloud="{model_point_cloud}"
            transform_pose="{model_to_real_pose}"
            output_cloud="{aligned_model_cloud}"
          />
          <Control ID="Fallback">
            <Decorator ID="Timeout" msec="100">
              <Action
                ID="PublishTF"
                pose="{object_pose_stamped_estimate}"
                child_frame_id="object_frame"
                publish_rate="5"
              />
            </Decorator>
            <Action ID="AlwaysSuccess" />
          </Control>
          <Action
            ID="SendPointCloudToUI"
            point_cloud="{aligned_model_cloud}"
            pcd_topic="/pcd_pointcloud_captures"
          />
          <Action
            ID="TransformPoseWithPose"
            input_pose="{object_pose_stamped_estimate}"
            transform_pose="{model_to_real_pose}"
            output_pose="{model_world}"
          />
          <Control ID="Fallback">
            <Decorator ID="Timeout" msec="1000">
              <Action
                ID="PublishTF"
                pose="{model_world}"
                child_frame_id="object_frame_new"
                publish_rate="5"
              />
            </Decorator>
            <Action ID="AlwaysSuccess" />
          </Control>
          <Action
            ID="TransformPoseFrame"
            input_pose="{model_world}"
            target_frame_id="object_frame_new"
            output_pose="{model_object}"
          />
          <Action
            ID="TransformPose"
            input_pose="{model_object}"
            translation_xyz="0.0;0.0;0.28"
            quaternion_xyzw="-0.707107;0.707107;0.0;0.0"
            output_pose="{hole_object}"
          />
          <Action
            ID="TransformPoseFrame"
            input_pose="{hole_object}"
            target_frame_id="world"
            output_pose="{hole_object}"
          />
          <Control ID="Fallback">
            <Decorator ID="Timeout" msec="1000">
              <Action
                ID="PublishTF"
                pose="{hole_object}"
                child_frame_id="object_hole"
                publish_rate="5"
              />
            </Decorator>
            <Action ID="AlwaysSuccess" />
          </Control>
        </Control>
      </Control>
      <Action ID="InitializeMTCTask" task_id="" task="{mtc_task}" />
      <Action ID="SetupMTCCurrentState" task="{mtc_task}" />
      <Action
        ID="SetupMTCPlanToPose"
        target_pose="{hole_object}"
        acceleration_scale_factor="1.000000"
        ik_frame="grasp_link"
        link_padding="0.000000"
        max_iterations="5000"
        monitored_stage="current state"
        planning_group_name="manipulator"
        task="{mtc_task}"
        trajectory_sampling_rate="100"
        velocity_scale_factor="1.000000"
      />
      <Action ID="PlanMTCTask" task="{mtc_task}" solution="{mtc_solution}" />
      <SubTree
        ID="Execute MTC Solution"
        solution="{mtc_solution}"
        goal_duration_tolerance="-1.0"
      />
      <Action
        ID="TransformPose"
        input_pose="{hole_object}"
        translation_xyz="0.0;0.0;-0.1"
        quaternion_xyzw="0.0;1.0;0.0;0.0"
        output_pose="{goal_pose}"
      />
      <Action ID="InitializeMTCTask" task_id="" task="{mtc_task}" />
      <Action ID="SetupMTCCurrentState" task="{mtc_task}" />
      <Action
        ID="SetupMTCMoveAlongFrameAxis"
        task="{mtc_task}"
        hand_frame="grasp_link"
        axis_frame="grasp_link"
        axis_x="0.0"
        axis_y="0.0"
        axis_z="1.0"
        max_distance="0.1"
        min_distance="0"
        planning_group_name="manipulator"
        velocity_scale=".2"
        acceleration_scale="1.0"
        ignore_environment_collisions="false"
      />
      <Action ID="PlanMTCTask" task="{mtc_task}" solution="{mtc_solution}" />
      <SubTree ID="Re-Zero Force-Torque Sensors" _collapsed="true" />
      <SubTree
        ID="Execute MTC Solution"
        solution="{mtc_solution}"
        goal_duration_tolerance="-1.0"
      />
      <Action
        ID="SwitchController"
        activate_controllers="velocity_force_controller"
        activate_asap="true"
        automatic_deactivation="true"
        controller_list_action_name="/controller_manager/list_controllers"
        controller_switch_action_name="/controller_manager/switch_controller"
        strictness="1"
        timeout="-1.0"
      />
      <Action
        ID="CreateTwistStamped"
        angular_velocity_xyz="0.0;0.0;0.0"
        linear_velocity_xyz="0.0;0.0;0.0"
        twist_stamped="{desired_twist}"
        reference_frame="world"
      />
      <Action
        ID="UnpackTwistStampedMessage"
        name="UnpackTwistStampedMessage"
        twist="{twist}"
        header="{header}"
        twist_stamped="{desired_twist}"
      />
      <Action
        ID="CreateWrenchStamped"
        torque_xyz="0.0;0.0;0.0"
        force_xyz="0.0;0.0;0.0"
        wrench_stamped="{desired_wrench}"
        reference_frame="world"
      />
      <Action
        ID="UnpackWrenchStampedMessage"
        name="UnpackWrenchStampedMessage"
        wrench="{wrench}"
        header="{header}"
        wrench_stamped="{desired_wrench}"
      />
      <Control ID="Parallel" success_count="1" failure_count="1">
        <Action
          ID="PublishVelocityForceCommand"
          force_controlled_axes="1;1;1;1;1;1"
          publish_rate="10"
          twist="{twist}"
          velocity_controlled_axes="0;0;0;0;0;0"
          velocity_force_controller_command_topic="/velocity_force_controller/command"
          wrench_gain="0.0"
          wrench="{wrench}"
        />
        <SubTree ID="Close Gripper" _collapsed="true" />
      </Control>
      <Decorator ID="Delay" delay_msec="1000">
        <Action
          ID="SwitchController"
          activate_controllers="joint_trajectory_admittance_controller"
          activate_asap="true"
          automatic_deactivation="true"
          controller_list_action_name="/controller_manager/list_controllers"
          controller_switch_action_name="/controller_manager/switch_controller"
          strictness="1"
          timeout="-1.0"
        />
      </Decorator>
    </Control>
  </BehaviorTree>
  <TreeNodesModel>
    <SubTree ID="Compliant Grasp RAFTI VFC">
      <MetadataFields>
        <Metadata subcategory="Application - Advanced Examples" />
      </MetadataFields>
    </SubTree>
  </TreeNodesModel>
</root>
