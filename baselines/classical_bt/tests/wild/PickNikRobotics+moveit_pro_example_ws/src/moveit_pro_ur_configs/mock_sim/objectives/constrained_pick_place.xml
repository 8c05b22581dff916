<?xml version="1.0" encoding="UTF-8" ?>
<root BTCPP_format="4" main_tree_to_execute="Constrained Pick and Place">
  <!-- ////////// -->
  <BehaviorTree
    ID="Constrained Pick and Place"
    _description="More advanced example of picking and placing an (invisible) object with orientation constraints enforced on the gripper's motion"
    _favorite="true"
  >
    <Decorator ID="KeepRunningUntilFailure">
      <Control ID="Sequence">
        <!--Move to pick location-->
        <SubTree ID="Open Gripper" />
        <!--Note: Sampling based planners can be non-deterministic. The retry decorator improves the likelihood of success-->
        <SubTree
          ID="Move to Waypoint"
          waypoint_name="Grasp Right"
          joint_group_name="manipulator"
        />
        <!--Pick-->
        <SubTree ID="Close Gripper" />
        <!--Move to place (drop) location-->
        <SubTree
          ID="Move to Waypoint"
          joint_group_name="manipulator"
          waypoint_name="Grasp Left"
          link_padding="0.0"
          orientation_constraint="[{link_name: grasp_link, angle_tolerance: 0.2}]"
        />
      </Control>
    </Decorator>
  </BehaviorTree>
  <TreeNodesModel>
    <SubTree ID="Constrained Pick and Place">
      <MetadataFields>
        <Metadata subcategory="Application - Advanced Examples" />
        <Metadata runnable="true" />
      </MetadataFields>
    </SubTree>
  </TreeNodesModel>
</root>
