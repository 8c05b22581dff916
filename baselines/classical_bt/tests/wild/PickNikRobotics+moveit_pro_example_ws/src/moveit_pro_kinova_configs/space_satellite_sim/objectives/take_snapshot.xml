<?xml version="1.0" encoding="UTF-8" ?>
<root BTCPP_format="4" main_tree_to_execute="Take Snapshot">
  <!--//////////-->
  <BehaviorTree
    ID="Take Snapshot"
    _description="Take a pointcloud snapshot of the scene with a depth camera"
    _favorite="true"
  >
    <Control ID="Sequence">
      <!-- Clear out old snapshot data -->
      <Action ID="ClearSnapshot" />
      <Action ID="GetPointCloud" topic_name="/wrist_camera/points" />
      <Action ID="SendPointCloudToUI" />
    </Control>
  </BehaviorTree>
  <TreeNodesModel>
    <SubTree ID="Take Snapshot">
      <MetadataFields>
        <Metadata subcategory="Application - Basic Examples" />
      </MetadataFields>
    </SubTree>
  </TreeNodesModel>
</root>
