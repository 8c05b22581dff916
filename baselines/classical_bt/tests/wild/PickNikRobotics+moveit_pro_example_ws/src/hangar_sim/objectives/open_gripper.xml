<?xml version="1.0" encoding="utf-8" ?>
<root BTCPP_format="4" main_tree_to_execute="Open Gripper">
  <BehaviorTree
    ID="Open Gripper"
    _description="Open the gripper"
    _favorite="false"
  >
    <Control ID="Sequence" name="root">
      <!--Not used in this config-->
      <Action ID="AlwaysFailure" />
    </Control>
  </BehaviorTree>
  <TreeNodesModel>
    <SubTree ID="Open Gripper">
      <MetadataFields>
        <Metadata subcategory="Grasping" />
        <Metadata runnable="false" />
      </MetadataFields>
    </SubTree>
  </TreeNodesModel>
</root>
