<?xml version="1.0" encoding="UTF-8" ?>
<root BTCPP_format="4" main_tree_to_execute="Move Home">
  <!--//////////-->
  <BehaviorTree
    ID="Move Home"
    _description="Move the Robot to Home Position"
    _favorite="true"
  >
    <Control ID="Sequence" name="TopLevelSequence">
      <SubTree ID="Move to Waypoint" _collapsed="true" waypoint_name="Home" />
    </Control>
  </BehaviorTree>
  <TreeNodesModel>
    <SubTree ID="Move Home">
      <MetadataFields>
        <Metadata runnable="true" />
        <Metadata subcategory="Motion - Execute" />
      </MetadataFields>
    </SubTree>
  </TreeNodesModel>
</root>
