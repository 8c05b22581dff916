<?xml version="1.0" encoding="UTF-8" ?>
<root BTCPP_format="4" main_tree_to_execute="Sample April Tag">
  <!--//////////-->
  <BehaviorTree
    ID="Sample April Tag"
    _description="Samples the pose of an AprilTag and returns the average measurement."
    _favorite="false"
  >
    <Decorator ID="Repeat" num_cycles="{num_samples}" name="SamplePose">
      <Control ID="Sequence">
        <Action
          ID="GetCameraInfo"
          topic_name="/wrist_camera/camera_info"
          message_out="{camera_info}"
        />
        <Decorator ID="RetryUntilSuccessful" num_attempts="5">
          <Control ID="Sequence">
            <Action
              ID="GetImage"
              topic_name="/wrist_camera/color"
              message_out="{image}"
            />
            <Action
              ID="DetectAprilTags"
              image="{image}"
              camera_info="{camera_info}"
              detections="{detections}"
              apriltag_family_name="36h11"
              max_hamming="0"
              n_threads="1"
              quad_decimate="2.0"
              quad_sigma="0.0"
              refine_edges="true"
              tag_size="0.1"
            />
            <Action
              ID="GetDetectionPose"
              detections="{detections}"
              target_label=""
              detection_pose="{detection_pose}"
              target_id="{tag_id}"
            />
          </Control>
        </Decorator>
        <Action
          ID="AveragePoseStamped"
          pose_sample="{detection_pose}"
          avg_pose="{avg_pose}"
          max_distance="{max_distance}"
          max_rotation="{max_rotation}"
          num_samples="{num_samples}"
          run_continuously="false"
        />
      </Control>
    </Decorator>
  </BehaviorTree>
  <TreeNodesModel>
    <SubTree ID="Sample April Tag">
      <inout_port name="tag_id" default="-1" />
      <MetadataFields>
        <Metadata subcategory="Perception - Image Processing" />
        <Metadata runnable="false" />
      </MetadataFields>
    </SubTree>
  </TreeNodesModel>
</root>
