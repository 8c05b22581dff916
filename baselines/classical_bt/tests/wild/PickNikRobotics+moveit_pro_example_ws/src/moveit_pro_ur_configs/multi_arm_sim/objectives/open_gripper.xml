<?xml version="1.0" ?>
<root BTCPP_format="4" main_tree_to_execute="Open Gripper">
  <!-- ////////// -->
  <BehaviorTree ID="Open Gripper" _description="Open the first gripper">
    <Control ID="Sequence" name="root">
      <Action
        ID="MoveGripperAction"
        gripper_command_action_name="/first_robotiq_gripper_controller/gripper_cmd"
        position="0.05"
      />
    </Control>
  </BehaviorTree>
  <TreeNodesModel>
    <SubTree ID="Open Gripper">
      <MetadataFields>
        <Metadata subcategory="Grasping" />
      </MetadataFields>
    </SubTree>
  </TreeNodesModel>
</root>
