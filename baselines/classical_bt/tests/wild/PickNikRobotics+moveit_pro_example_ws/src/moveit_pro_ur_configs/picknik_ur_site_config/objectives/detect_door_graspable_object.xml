<?xml version="1.0" encoding="UTF-8" ?>
<root BTCPP_format="4" main_tree_to_execute="Detect Door Graspable Object">
  <!-- ////////// -->
  <BehaviorTree
    ID="Detect Door Graspable Object"
    _description="Segments out a door from an input depth image and attempts to fit an output GraspableObject."
  >
    <!-- TODO: need to be directly in front of door for this objective to work until GetGraspableObjectsFromMasks3D calculates the collision more robustly for non cuboid objects. -->
    <Control ID="Sequence" name="TopLevelSequence">
      <!-- Get the point cloud from the wrist camera -->
      <Action
        ID="GetCameraInfo"
        topic_name="/wrist_mounted_camera/color/camera_info"
        message_out="{camera_info}"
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
      <Action
        ID="SendPointCloudToUI"
        point_cloud="{point_cloud}"
        pcd_topic="/pcd_pointcloud_captures"
      />
      <Action
        ID="GetImage"
        topic_name="/wrist_mounted_camera/color/image_raw"
        message_out="{image}"
      />
      <!-- Segment out 2D masks and then convert to 3D masks and visualize in UI -->
      <Action
        ID="GetMasks2DAction"
        image="{image}"
        action_name="get_masks_2d_maskrcnn"
        min_confidence="0.8"
        max_nms_iou="0.8"
        min_relative_area="0.05"
        max_relative_area="0.8"
        timeout_sec="15.0"
        masks2d="{masks2d}"
        valid_classes="{detection_classes}"
      />
      <Action
        ID="GetMasks3DFromMasks2D"
        point_cloud="{point_cloud}"
        masks2d="{masks2d}"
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
      <!-- Convert 3D mask into graspable object, but as we don't need it for MTC  -->
      <Decorator ID="ForceSuccess">
        <Action
          ID="GetGraspableObjectsFromMasks3D"
          point_cloud="{point_cloud}"
          masks3d="{masks3d}"
          base_frame="world"
          plane_inlier_threshold="0.01"
          minimum_face_area="0.000625"
          face_separation_threshold="0.02"
          graspable_objects="{door_objects}"
        />
      </Decorator>
      <Decorator ID="ForceSuccess">
        <Decorator ID="ForEach" vector_in="{door_objects}" out="{door_object}">
          <Action ID="AlwaysFailure" />
        </Decorator>
      </Decorator>
    </Control>
  </BehaviorTree>
  <TreeNodesModel>
    <SubTree ID="Detect Door Graspable Object">
      <MetadataFields>
        <Metadata subcategory="Perception - ML" />
      </MetadataFields>
    </SubTree>
  </TreeNodesModel>
</root>
