<?xml version="1.0" encoding="UTF-8" ?>
<root BTCPP_format="4" main_tree_to_execute="Move Left Home">
  <!--//////////-->
  <BehaviorTree
    ID="Move Left Home"
    _description="Move the left arm to the home position"
    _favorite="false"
  >
    <Control ID="Sequence" name="TopLevelSequence">
      <SubTree
        ID="Move to Waypoint"
        _collapsed="true"
        controller_action_server="/left_joint_trajectory_admittance_controller/follow_joint_trajectory"
        controller_names="left_joint_trajectory_admittance_controller"
        joint_group_name="left_manipulator"
        waypoint_name="Home"
      />
    </Control>
  </BehaviorTree>
  <TreeNodesModel>
    <SubTree ID="Move Left Home">
      <MetadataFields>
        <Metadata runnable="true" />
        <Metadata subcategory="Motion - Execute" />
      </MetadataFields>
    </SubTree>
  </TreeNodesModel>
</root>
