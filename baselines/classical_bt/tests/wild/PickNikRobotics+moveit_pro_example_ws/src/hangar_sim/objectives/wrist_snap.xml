<root BTCPP_format="4" main_tree_to_execute="Take Wrist Camera Snapshot">
  <!--//////////-->
  <BehaviorTree
    ID="Take Wrist Camera Snapshot"
    _description="Capture a point cloud snapshot of the wrist camera and send it to the UI"
    _favorite="false"
  >
    <Control ID="Sequence" name="TopLevelSequence">
      <!-- Do not clear snapshots first, so we can take multiple snapshots from different angles -->
      <Action ID="GetPointCloud" topic_name="/wrist_camera/points" />
      <Action ID="SendPointCloudToUI" />
    </Control>
  </BehaviorTree>
  <TreeNodesModel>
    <SubTree ID="Take Wrist Camera Snapshot">
      <MetadataFields>
        <Metadata subcategory="Application - Basic Examples" />
      </MetadataFields>
    </SubTree>
  </TreeNodesModel>
</root>
