<root BTCPP_format="4" main_tree_to_execute="Deactivate Vacuum">
  <!--//////////-->
  <BehaviorTree
    ID="Deactivate Vacuum"
    _description="Deactivate the vacuum gripper"
  >
    <Control ID="Sequence" name="root">
      <Action
        ID="MoveGripperAction"
        position="0"
        gripper_command_action_name="/suction_cup_controller/gripper_cmd"
      />
    </Control>
  </BehaviorTree>
  <TreeNodesModel>
    <SubTree ID="Deactivate Vacuum">
      <MetadataFields>
        <Metadata subcategory="Grasping" />
      </MetadataFields>
    </SubTree>
  </TreeNodesModel>
</root>
