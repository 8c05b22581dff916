<?xml version="1.0" encoding="UTF-8" ?>
<root BTCPP_format="4" main_tree_to_execute="Point-to-Point Trajectory">
  <!--//////////-->
  <BehaviorTree
    ID="Point-to-Point Trajectory"
    _description="Example showing how to create and execute a point-to-point trajectory without planning motion around obstacles."
    _favorite="false"
  >
    <Control ID="Sequence" name="TopLevelSequence">
      <Action
        ID="RetrieveWaypoint"
        joint_group_name="manipulator"
        waypoint_joint_state="{target_joint_state}"
        waypoint_name="Arm Forward"
      />
      <SubTree
        ID="Interpolate to Joint State"
        _collapsed="false"
        controller_names="joint_trajectory_controller"
        target_joint_state="{target_joint_state}"
        execution_pipeline="jtc"
        controller_action_server="/joint_trajectory_controller/follow_joint_trajectory"
        acceleration_scale_factor="1.0"
      />
    </Control>
  </BehaviorTree>
  <TreeNodesModel>
    <SubTree ID="Point-to-Point Trajectory">
      <MetadataFields>
        <Metadata runnable="true" />
        <Metadata subcategory="Training Examples" />
      </MetadataFields>
    </SubTree>
  </TreeNodesModel>
</root>
