<?xml version="1.0" encoding="UTF-8" ?>
<root BTCPP_format="4" main_tree_to_execute="Writing Demo">
  <!--//////////-->
  <BehaviorTree
    ID="Writing Demo"
    _description="Pick up a pen, draw a text on a flat surface, and place the pen back."
    _favorite="true"
  >
    <Control ID="Sequence">
      <SubTree
        ID="Move to Waypoint"
        _collapsed="true"
        controller_action_server="/joint_trajectory_admittance_controller/follow_joint_trajectory"
        controller_names="joint_trajectory_admittance_controller"
        joint_group_name="manipulator"
        waypoint_name="Home"
      />
      <Action
        ID="CreatePoseStamped"
        reference_frame="world"
        pose_stamped="{pose_stamped}"
        orientation_xyzw="-0.7073883;0.7068252;0.0000327;0.0000328"
        position_xyz="0.4;0.0;0.02"
        name="Create center pose"
      />
      <Action
        ID="VisualizePose"
        marker_lifetime="0.000000"
        marker_name="pose"
        marker_size="0.100000"
        pose="{pose_stamped}"
      />
      <Decorator ID="Repeat" num_cycles="-1">
        <Control ID="Sequence" name="TopLevelSequence">
          <SubTree
            ID="Draw and Wipe"
            _collapsed="false"
            file_path="moveit_pro.yaml"
            center="{pose_stamped}"
          />
          <SubTree
            ID="Draw and Wipe"
            _collapsed="true"
            file_path="loves.yaml"
            center="{pose_stamped}"
          />
          <SubTree
            ID="Draw and Wipe"
            _collapsed="true"
            file_path="franka.yaml"
            center="{pose_stamped}"
          />
        </Control>
      </Decorator>
    </Control>
  </BehaviorTree>
  <TreeNodesModel>
    <SubTree ID="Writing Demo">
      <MetadataFields>
        <Metadata runnable="true" />
        <Metadata subcategory="Motion - Execute" />
      </MetadataFields>
    </SubTree>
  </TreeNodesModel>
</root>
