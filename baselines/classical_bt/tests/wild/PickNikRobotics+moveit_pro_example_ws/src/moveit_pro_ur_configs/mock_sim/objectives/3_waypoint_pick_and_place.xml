<?xml version="1.0" encoding="UTF-8" ?>
<root BTCPP_format="4" main_tree_to_execute="3 Waypoints Pick and Place">
  <!--//////////-->
  <BehaviorTree
    ID="3 Waypoints Pick and Place"
    _description="Basic example of repeatedly grabbing a small (invisible) object, placing it at desired destination, and then moving back to a home position"
    _favorite="true"
  >
    <Control ID="Sequence">
      <!--Reset the planning scene to ensure no old collision objects are hanging around-->
      <Action ID="ClearSnapshot" />
      <!--Setup the environment to its "home" configuration - move to center and open gripper-->
      <SubTree
        ID="Move to Waypoint"
        waypoint_name="Look at Machine"
        joint_group_name="manipulator"
      />
      <Action
        ID="MoveGripperAction"
        gripper_command_action_name="/robotiq_gripper_controller/gripper_cmd"
        position="0"
      />
      <!--Run pick and place on loop-->
      <Decorator ID="KeepRunningUntilFailure">
        <Control ID="Sequence">
          <!--Pick object from left, put it down at the CNC machine, and go back to center pose-->
          <Control ID="Sequence">
            <SubTree
              ID="Move to Waypoint"
              waypoint_name="Grasp Left"
              joint_group_name="manipulator"
            />
            <Action
              ID="MoveGripperAction"
              gripper_command_action_name="/robotiq_gripper_controller/gripper_cmd"
              position="0.7929"
            />
            <SubTree
              ID="Move to Waypoint"
              waypoint_name="Look at Machine"
              joint_group_name="manipulator"
            />
            <SubTree
              ID="Move to Waypoint"
              waypoint_name="Grasp Machine"
              joint_group_name="manipulator"
            />
            <Action
              ID="MoveGripperAction"
              gripper_command_action_name="/robotiq_gripper_controller/gripper_cmd"
              position="0"
            />
            <SubTree
              ID="Move to Waypoint"
              waypoint_name="Look at Machine"
              joint_group_name="manipulator"
            />
          </Control>
          <!--Pick object from the CNC machine, put it down on the right, and go back to center pose-->
          <Control ID="Sequence">
            <SubTree
              ID="Move to Waypoint"
              waypoint_name="Grasp Machine"
              joint_group_name="manipulator"
            />
            <Action
              ID="MoveGripperAction"
              gripper_command_action_name="/robotiq_gripper_controller/gripper_cmd"
              position="0.7929"
            />
            <SubTree
              ID="Move to Waypoint"
              waypoint_name="Look at Machine"
              joint_group_name="manipulator"
            />
            <SubTree
              ID="Move to Waypoint"
              waypoint_name="Grasp Left"
              joint_group_name="manipulator"
            />
            <Action
              ID="MoveGripperAction"
              gripper_command_action_name="/robotiq_gripper_controller/gripper_cmd"
              position="0"
            />
            <SubTree
              ID="Move to Waypoint"
              waypoint_name="Look at Machine"
              joint_group_name="manipulator"
            />
          </Control>
        </Control>
      </Decorator>
    </Control>
  </BehaviorTree>
  <TreeNodesModel>
    <SubTree ID="3 Waypoint Pick and Place">
      <MetadataFields>
        <Metadata subcategory="Application - Basic Examples" />
      </MetadataFields>
    </SubTree>
  </TreeNodesModel>
</root>
