<root BTCPP_format="4" main_tree_to_execute="Take Scene Camera Snapshot">
  <!--//////////-->
  <BehaviorTree
    ID="Take Scene Camera Snapshot"
    _description="Capture a point cloud snapshot of the scene camera and send it to the UI"
    _favorite="false"
  >
    <Control ID="Sequence" name="TopLevelSequence">
      <!--Clear out old snapshot data-->
      <Action ID="ClearSnapshot" />
      <Action ID="GetPointCloud" topic_name="/scene_camera/points" />
      <Action ID="SendPointCloudToUI" />
    </Control>
  </BehaviorTree>
  <TreeNodesModel>
    <SubTree ID="Take Scene Camera Snapshot">
      <MetadataFields>
        <Metadata subcategory="Application - Basic Examples" />
      </MetadataFields>
    </SubTree>
  </TreeNodesModel>
</root>
