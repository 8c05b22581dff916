<?xml version="1.0" encoding="UTF-8" ?>
<root BTCPP_format="4" main_tree_to_execute="Pick April Tag Labeled Object">
  <!--//////////-->
  <BehaviorTree
    ID="Pick April Tag Labeled Object"
    _description="Picks up an object that has an AprilTag marker."
    _favorite="true"
  >
    <Control ID="Sequence" name="TopLevelSequence">
      <SubTree ID="Look at table" _collapsed="true" />
      <Action ID="ClearSnapshot" />
      <SubTree ID="Take wrist camera snapshot" _collapsed="true" />
      <Control ID="Sequence" name="Setup">
        <SubTree ID="Open Gripper" />
      </Control>
      <Action
        ID="GetCameraInfo"
        topic_name="/wrist_camera/camera_info"
        message_out="{camera_info}"
        message_timeout_sec="5.000000"
      />
      <Action
        ID="GetImage"
        topic_name="/wrist_camera/color"
        message_out="{image}"
        message_timeout_sec="5.000000"
      />
      <SubTree
        ID="Get AprilTag Pose from Image"
        image="{image}"
        camera_info="{camera_info}"
        _collapsed="true"
        detection_pose="{detection_pose}"
      />
      <Action
        ID="TransformPose"
        output_pose="{view_pose}"
        input_pose="{detection_pose}"
        quaternion_xyzw="1.0;0.0;0.0;0.0"
        translation_xyz="0;0.1;0.15"
      />
      <SubTree
        ID="Plan Move To Pose"
        target_pose="{view_pose}"
        move_to_pose_solution="{move_to_pose_solution}"
      />
      <SubTree
        ID="Execute MTC Solution"
        solution="{move_to_pose_solution}"
        goal_duration_tolerance="-1.0"
      />
      <Action
        ID="GetImage"
        topic_name="/wrist_camera/color"
        message_out="{image}"
        message_timeout_sec="5.000000"
      />
      <SubTree
        ID="Get AprilTag Pose from Image"
        image="{image}"
        camera_info="{camera_info}"
        _collapsed="true"
        detection_pose="{detection_pose}"
      />
      <Action
        ID="TransformPose"
        output_pose="{offset_pose}"
        input_pose="{detection_pose}"
        quaternion_xyzw="1;0;0;0"
        translation_xyz="0;0;0.01"
      />
      <SubTree
        ID="Pick from Pose"
        _collapsed="true"
        grasp_pose="{offset_pose}"
        approach_distance="0.1"
        retract_xyz="0;0;-0.1"
      />
    </Control>
  </BehaviorTree>
  <TreeNodesModel>
    <SubTree ID="Pick April Tag Labeled Object">
      <MetadataFields>
        <Metadata subcategory="Application - Advanced Examples" />
        <Metadata runnable="true" />
      </MetadataFields>
    </SubTree>
  </TreeNodesModel>
</root>
