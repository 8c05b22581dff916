<?xml version="1.0" ?>
<root BTCPP_format="4" main_tree_to_execute="Clear Snapshot">
  <!-- ////////// -->
  <BehaviorTree
    ID="Clear Snapshot"
    _description="Clear the point cloud snapshot"
  >
    <Action ID="ClearSnapshot" />
  </BehaviorTree>
  <TreeNodesModel>
    <SubTree ID="Clear Snapshot">
      <MetadataFields>
        <Metadata subcategory="Perception - 3D Point Cloud" />
      </MetadataFields>
    </SubTree>
  </TreeNodesModel>
</root>
