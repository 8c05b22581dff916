<?xml version="1.0" encoding="UTF-8" ?>
<root BTCPP_format="4" main_tree_to_execute="Move to Folded">
  <!--//////////-->
  <BehaviorTree
    ID="Move to Folded"
    _description="Move arm to folded position"
    _favorite="true"
  >
    <Control ID="Sequence" name="TopLevelSequence">
      <SubTree ID="Move to Waypoint" _collapsed="true" waypoint_name="Home" />
    </Control>
  </BehaviorTree>
  <TreeNodesModel>
    <SubTree ID="Move to Folded">
      <MetadataFields>
        <Metadata runnable="true" />
        <Metadata subcategory="Application - Basic Examples" />
      </MetadataFields>
    </SubTree>
  </TreeNodesModel>
</root>
