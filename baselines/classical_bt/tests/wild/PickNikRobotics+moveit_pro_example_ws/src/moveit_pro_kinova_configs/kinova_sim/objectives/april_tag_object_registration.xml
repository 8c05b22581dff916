<?xml version="1.0" encoding="UTF-8" ?>
<root BTCPP_format="4" main_tree_to_execute="April Tag Object Registration">
  <!--//////////-->
  <BehaviorTree
    ID="April Tag Object Registration"
    _description="Estimate the pose of an object using ICP."
    _favorite="true"
    _hardcoded="false"
  >
    <Control ID="Sequence" name="TopLevelSequence">
      <SubTree ID="Move to Waypoint" waypoint_name="View Satellite" />
      <Action ID="ClearSnapshot" />
      <SubTree ID="Open Gripper" _collapsed="true" />
      <SubTree ID="Take Snapshot" _collapsed="true" />
      <SubTree
        ID="Sample April Tag"
        _collapsed="true"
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
            point_cloud_topic_name="/wrist_camera/points"
            rgb_image_topic_name="/wrist_camera/color"
            rgb_camera_info_topic_name="/wrist_camera/camera_info"
            point_cloud="{point_cloud}"
            rgb_image="{rgb_image}"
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
            max_correspondence_distance="0.01"
            target_pose_in_base_frame="{model_to_real_pose}"
            max_iterations="5"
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
            translation_xyz="0.155;-0.1075;0.0"
            quaternion_xyzw="0.5;-0.5;-0.5;0.5"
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
      <Action
        ID="TransformPose"
        input_pose="{hole_object}"
        translation_xyz="0.0;0.0;-0.11"
        quaternion_xyzw="0.0;0.0;0.0;1.0"
        output_pose="{goal_pose}"
      />
      <Action
        ID="TransformPose"
        input_pose="{goal_pose}"
        translation_xyz="0.0;0.1;0.0"
        quaternion_xyzw="0.0;0.0;0.0;1.0"
        output_pose="{initial_goal_pose}"
      />
      <Control ID="Fallback">
        <Decorator ID="Timeout" msec="1000">
          <Action
            ID="PublishTF"
            pose="{goal_pose}"
            child_frame_id="goal_pose"
            publish_rate="5"
          />
        </Decorator>
        <Action ID="AlwaysSuccess" />
      </Control>
      <Action ID="ResetVector" vector="{pose_stamped_vector}" />
      <Action
        ID="PushBackVector"
        input_vector="{pose_stamped_vector}"
        element="{initial_goal_pose}"
        output_vector="{pose_stamped_vector}"
      />
      <Action
        ID="PushBackVector"
        input_vector="{pose_stamped_vector}"
        element="{goal_pose}"
        output_vector="{pose_stamped_vector}"
      />
      <Action
        ID="PushBackVector"
        input_vector="{pose_stamped_vector}"
        element="{hole_object}"
        output_vector="{pose_stamped_vector}"
      />
      <Action
        ID="VisualizePose"
        marker_lifetime="0.000000"
        marker_name="pose"
        marker_size="0.100000"
        pose="{hole_object}"
      />
      <Control ID="Fallback">
        <Action
          ID="PlanCartesianPath"
          trajectory_timing="[{mode: time_optimal, velocity_scale_factor: 0.2, acceleration_scale_factor: 0.5}]"
          debug_solution="{debug_solution}"
          blending_radius="0.020000"
          position_only="false"
          joint_trajectory_msg="{joint_trajectory_msg}"
          tip_links="grasp_link"
          planning_group_name="manipulator"
          path="{pose_stamped_vector}"
          ik_cartesian_space_density="0.010000"
          ik_joint_space_density="0.100000"
          tip_offset="0;0;0.05;0;0;0"
        />
        <Action
          ID="WaitForMTCSolutionApproval"
          solution="{debug_solution}"
          cartesian_path_links="grasp_link"
        />
      </Control>
      <Action
        ID="WaitForMTCSolutionApproval"
        solution="{debug_solution}"
        cartesian_path_links="grasp_link"
      />
      <Control ID="Fallback">
        <Action ID="ExecuteTrajectory" />
        <Action ID="AlwaysSuccess" />
      </Control>
      <SubTree ID="Close Gripper" _collapsed="true" />
    </Control>
  </BehaviorTree>
  <TreeNodesModel>
    <SubTree ID="April Tag Object Registration">
      <MetadataFields>
        <Metadata subcategory="Application - Advanced Examples" />
      </MetadataFields>
    </SubTree>
  </TreeNodesModel>
</root>
