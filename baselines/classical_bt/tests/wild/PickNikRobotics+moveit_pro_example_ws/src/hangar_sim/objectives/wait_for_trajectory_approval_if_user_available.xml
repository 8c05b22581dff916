<?xml version="1.0" encoding="UTF-8" ?>
<root
  BTCPP_format="4"
  main_tree_to_execute="Wait for Trajectory Approval if User Available"
>
  <BehaviorTree
    ID="Wait for Trajectory Approval if User Available"
    _description="Preview a shared pointer to an MTC Solution object via an input data port if a user is available."
  >
    <Control ID="Fallback" name="wait_for_approval_if_user_available">
      <Decorator ID="Inverter">
        <Action ID="IsUserAvailable" />
      </Decorator>
      <Action
        ID="WaitForMTCSolutionApproval"
        solution="{solution}"
        cartesian_path_links="ridgeback_base_link;grasp_link"
      />
    </Control>
  </BehaviorTree>
  <TreeNodesModel>
    <SubTree ID="Wait for Trajectory Approval if User Available">
      <MetadataFields>
        <Metadata subcategory="User Input" />
        <Metadata runnable="false" />
      </MetadataFields>
    </SubTree>
  </TreeNodesModel>
</root>
