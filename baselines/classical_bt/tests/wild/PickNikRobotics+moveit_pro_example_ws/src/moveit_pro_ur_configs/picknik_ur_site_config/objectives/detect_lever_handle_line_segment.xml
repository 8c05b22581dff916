<?xml version="1.0" encoding="UTF-8" ?>
<root BTCPP_format="4" main_tree_to_execute="Detect Lever Handle Line Segment">
  <!-- ////////// -->
  <BehaviorTree
    ID="Detect Lever Handle Line Segment"
    _description="Detects a lever-handle Line Segment from a depth image and returns 2 PoseStampeds to represent the handle."
  >
    <Control ID="Sequence" name="TopLevelSequence">
      <!-- Get the point cloud from the wrist camera -->
      <Control ID="Sequence" name="GetDepthImage">
        <Action
          ID="GetCameraInfo"
          topic_name="/wrist_mounted_camera/color/camera_info"
          message_out="{camera_info}"
        />
        <Action
          ID="GetImage"
          topic_name="/wrist_mounted_camera/color/image_raw"
          message_out="{image}"
        />
        <Action
          ID="GetPointCloud"
          topic_name="/wrist_mounted_camera/depth/color/points"
          message_out="{point_cloud}"
        />
        <Action
          ID="UpdatePlanningSceneService"
          point_cloud="{point_cloud}"
          point_cloud_service="/point_cloud_service"
        />
      </Control>
      <!-- Segment out 2D masks and then convert to 3D masks and visualize in UI -->
      <Action
        ID="GetMasks2DAction"
        image="{image}"
        action_name="get_masks_2d_maskrcnn"
        min_confidence="0.8"
        max_nms_iou="0.8"
        min_relative_area="0"
        max_relative_area="1"
        timeout_sec="10.0"
        masks2d="{handle_masks2d}"
        valid_classes="handle"
      />
      <Action
        ID="GetMasks3DFromMasks2D"
        point_cloud="{point_cloud}"
        masks2d="{handle_masks2d}"
        camera_info="{camera_info}"
        masks3d="{masks3d}"
      />
      <Decorator ID="ForEach" vector_in="{masks3d}" out="{mask3d}">
        <Control ID="Sequence">
          <Action
            ID="GetPointCloudFromMask3D"
            point_cloud="{point_cloud}"
            mask3d="{mask3d}"
            point_cloud_fragment="{point_cloud_fragment}"
          />
          <Action
            ID="SendPointCloudToUI"
            point_cloud="{point_cloud_fragment}"
            pcd_topic="/pcd_pointcloud_captures"
          />
        </Control>
      </Decorator>
      <!-- Fit a line segment to the 3D mask -->
      <Action
        ID="FitLineSegmentToMask3D"
        point_cloud="{point_cloud}"
        mask3d="{mask3d}"
        base_frame="world"
        max_distance_from_line_for_inlier="0.01"
        line_segment_poses="{handle_poses}"
      />
      <Action
        ID="LogMessage"
        message="Successfully extracted necessary subframes for the detected lever handle."
        log_level="info"
      />
    </Control>
  </BehaviorTree>
  <TreeNodesModel>
    <SubTree ID="Detect Lever Handle Line Segment">
      <MetadataFields>
        <Metadata subcategory="Perception - ML" />
      </MetadataFields>
    </SubTree>
  </TreeNodesModel>
</root>
