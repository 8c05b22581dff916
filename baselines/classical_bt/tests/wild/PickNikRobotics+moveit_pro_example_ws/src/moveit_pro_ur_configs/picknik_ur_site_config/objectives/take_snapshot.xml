<?xml version="1.0" encoding="UTF-8" ?>
<root BTCPP_format="4" main_tree_to_execute="Take Snapshot">
  <!--//////////-->
  <BehaviorTree
    ID="Take Snapshot"
    _description="Take a point cloud snapshot and add to collision scene"
    _favorite="true"
  >
    <Control ID="Sequence">
      <Action ID="SwitchUIPrimaryView" primary_view_name="Visualization" />
      <Action
        ID="GetPointCloud"
        topic_name="/wrist_mounted_camera/depth/color/points"
        message_out="{point_cloud}"
        message_timeout_sec="15.000000"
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
    </Control>
  </BehaviorTree>
  <TreeNodesModel>
    <SubTree ID="Take Snapshot">
      <MetadataFields>
        <Metadata subcategory="Perception - 3D Point Cloud" />
      </MetadataFields>
    </SubTree>
  </TreeNodesModel>
</root>
