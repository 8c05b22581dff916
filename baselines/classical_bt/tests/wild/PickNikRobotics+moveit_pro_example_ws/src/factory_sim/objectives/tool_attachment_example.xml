<?xml version="1.0" encoding="UTF-8" ?>
<root BTCPP_format="4" main_tree_to_execute="Tool Attachment Example">
  <!--//////////-->
  <BehaviorTree
    ID="Tool Attachment Example"
    _description="Attach the black tool. If a tool is already attached, it will return it to the correct holder first."
    _favorite="true"
  >
    <Control ID="Sequence" name="TopLevelSequence">
      <SubTree ID="Automated Return Held Tool" _collapsed="true" />
      <Control ID="Sequence">
        <SubTree ID="Reset Planning Scene" _collapsed="true" />
        <SubTree ID="Setup Initial Planning Scene" _collapsed="true" />
      </Control>
      <SubTree
        ID="Pick Up Tool from Holder"
        _collapsed="true"
        tool_name="suction_gripper"
        tool_attach_site="suction_gripper_attach_site"
      />
      <Action ID="WaitForDuration" delay_duration="2" />
      <SubTree
        ID="Place Tool in Tool Holder"
        _collapsed="false"
        tool_object_name="suction_gripper"
        tool_name="suction_gripper"
        tool_return_site="suction_gripper_holder_site"
      />
    </Control>
  </BehaviorTree>
  <TreeNodesModel>
    <SubTree ID="Tool Attachment Example">
      <MetadataFields>
        <Metadata subcategory="Application - Advanced Examples" />
        <Metadata runnable="true" />
      </MetadataFields>
    </SubTree>
  </TreeNodesModel>
</root>
