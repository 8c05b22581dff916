<?xml version="1.0" encoding="UTF-8" ?>
<root BTCPP_format="4" main_tree_to_execute="Open Left Gripper">
  <!--//////////-->
  <BehaviorTree
    ID="Open Left Gripper"
    _description="Open the left gripper"
    _favorite="true"
  >
    <Control ID="Sequence" name="TopLevelSequence">
      <Action
        ID="MoveGripperAction"
        gripper_command_action_name="/left_gripper_controller/gripper_cmd"
        position="0.04"
        timeout="10.000000"
      />
    </Control>
  </BehaviorTree>
  <TreeNodesModel>
    <SubTree ID="Open Left Gripper">
      <MetadataFields>
        <Metadata runnable="true" />
        <Metadata subcategory="Grasping" />
      </MetadataFields>
    </SubTree>
  </TreeNodesModel>
</root>
