<?xml version="1.0" encoding="UTF-8" ?>
<root BTCPP_format="4" main_tree_to_execute="Setup Initial Planning Scene">
  <!--//////////-->
  <BehaviorTree
    ID="Setup Initial Planning Scene"
    _description="Sets the tools at their initial pose in the Planning Scene"
    _favorite="false"
  >
    <Control ID="Sequence" name="TopLevelSequence">
      <Action
        ID="CreatePoseStamped"
        pose_stamped="{suction_tool_pose}"
        reference_frame="suction_gripper_holder_site"
      />
      <Action
        ID="AddURDF"
        urdf_pose="{suction_tool_pose}"
        package_name="factory_sim"
        urdf_file_path="description/suction_tool.urdf"
        urdf_name="suction_gripper"
      />
      <Action
        ID="CreatePoseStamped"
        pose_stamped="{inspection_tool_pose}"
        reference_frame="inspection_tool_holder_site"
      />
      <Action
        ID="AddURDF"
        urdf_pose="{inspection_tool_pose}"
        package_name="factory_sim"
        urdf_file_path="description/inspection_tool.urdf"
        urdf_name="inspector"
      />
    </Control>
  </BehaviorTree>
  <TreeNodesModel>
    <SubTree ID="Setup Initial Planning Scene">
      <MetadataFields>
        <Metadata subcategory="Motion - Planning" />
      </MetadataFields>
    </SubTree>
  </TreeNodesModel>
</root>
