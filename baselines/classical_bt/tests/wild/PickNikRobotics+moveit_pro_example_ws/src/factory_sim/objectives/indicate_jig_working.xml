<?xml version="1.0" encoding="UTF-8" ?>
<root BTCPP_format="4" main_tree_to_execute="Indicate Jig Working">
  <!--//////////-->
  <BehaviorTree
    ID="Indicate Jig Working"
    _description="Visualizes mock stack light to show that there is a bracket part in the jig and it is being worked on."
  >
    <Control ID="Sequence">
      <Action
        ID="CreatePoseStamped"
        reference_frame="world"
        pose_stamped="{signal_light_pose}"
        position_xyz="-0.1;-1;0.2"
        name="Locate bracket jig state indicator"
      />
      <Action
        ID="VisualizeMesh"
        marker_lifetime="0.000000"
        mesh_path="package://factory_sim/objectives/signal_light_working.dae"
        mesh_pose="{signal_light_pose}"
        name="Indicate there is no bracket in jig"
      />
      <Action
        ID="CreatePoseStamped"
        reference_frame="world"
        position_xyz="-0.1;-1;0.6"
        pose_stamped="{jig_state_pose}"
      />
      <Action
        ID="VisualizePose"
        marker_lifetime="0.000000"
        marker_name="jig_state"
        marker_size="0.00100000"
        pose="{jig_state_pose}"
        marker_text="Jig Working"
      />
    </Control>
  </BehaviorTree>
  <TreeNodesModel>
    <SubTree ID="Indicate Jig Working">
      <MetadataFields>
        <Metadata runnable="true" />
        <Metadata subcategory="Jig State" />
      </MetadataFields>
    </SubTree>
  </TreeNodesModel>
</root>
