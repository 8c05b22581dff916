<?xml version="1.0" encoding="UTF-8" ?>
<root BTCPP_format="4" main_tree_to_execute="Segment Image from Prompt">
  <!--//////////-->
  <BehaviorTree
    ID="Segment Image from Prompt"
    _description="Run an ML model to find all objects and visualize the masks with bounding boxes."
    _favorite="true"
  >
    <Control ID="Sequence">
      <Action
        ID="GetImage"
        message_out="{image}"
        publisher_timeout_sec="5.000000"
        message_timeout_sec="5.000000"
        topic_name="/scene_camera/color"
      />
      <Action
        ID="GetMasks2DFromExemplar"
        model_package="moveit_pro_sam3"
        encoder_model_path="models/sam3_vision_encoder.onnx"
        decoder_model_path="models/sam3_decoder.onnx"
        geometry_encoder_model_path="models/sam3_geometry_encoder.onnx"
        text_encoder_model_path="models/sam3_text_encoder.onnx"
        confidence_threshold="0.5"
        target_image="{image}"
        text_prompt="a stove circular burner"
        masks2d="{masks2d}"
      />
      <Action
        ID="PublishMask2D"
        image="{image}"
        masks="{masks2d}"
        masks_visualization_topic="/masks_visualization"
        opacity="0.500000"
        bounding_box_labels="stove"
      />
      <Action
        ID="SwitchUIPrimaryView"
        primary_view_name="/masks_visualization"
      />
    </Control>
  </BehaviorTree>
  <TreeNodesModel>
    <SubTree ID="Segment Image from Prompt">
      <MetadataFields>
        <Metadata runnable="true" />
        <Metadata subcategory="Application - ML (GPU Recommended)" />
      </MetadataFields>
    </SubTree>
  </TreeNodesModel>
</root>
