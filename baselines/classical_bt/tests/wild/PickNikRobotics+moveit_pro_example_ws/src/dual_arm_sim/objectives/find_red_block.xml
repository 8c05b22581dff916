<?xml version="1.0" encoding="UTF-8" ?>
<root BTCPP_format="4" main_tree_to_execute="Find Red Block">
  <!--//////////-->
  <BehaviorTree ID="Find Red Block" _description="" _favorite="false">
    <Control ID="Sequence" name="TopLevelSequence">
      <SubTree
        ID="Find with prompt"
        _collapsed="false"
        prompt="a red block"
        object_centroid="{object_centroid}"
      />
    </Control>
  </BehaviorTree>
  <TreeNodesModel>
    <SubTree ID="Find Red Block">
      <MetadataFields>
        <Metadata runnable="true" />
        <Metadata subcategory="Perception - ML" />
      </MetadataFields>
      <inout_port name="object_centroid" default="{object_centroid}" />
    </SubTree>
  </TreeNodesModel>
</root>
