<?xml version="1.0" encoding="UTF-8" ?>
<root
  BTCPP_format="4"
  main_tree_to_execute="Segment Image from No Negative Text Prompt Subtree"
>
  <!--//////////-->
  <BehaviorTree
    ID="Segment Image from No Negative Text Prompt Subtree"
    _description="Run SAM3 text-based segmentation and visualize the masks."
    _favorite="false"
  >
    <Control ID="Sequence">
      <Action
        ID="GetImage"
        message_timeout_sec="5.000000"
        topic_name="{image_topic_name}"
        message_out="{image}"
      />
      <Action
        ID="GetMasks2DFromExemplar"
        model_package="{model_package}"
        encoder_model_path="{encoder_model_path}"
        decoder_model_path="{decoder_model_path}"
        geometry_encoder_model_path="{geometry_encoder_model_path}"
        text_encoder_model_path="{text_encoder_model_path}"
        confidence_threshold="{confidence_threshold}"
        target_image="{image}"
        text_prompt="{text_prompt}"
        masks2d="{masks2d}"
      />
      <Action
        ID="PublishMask2D"
        image="{image}"
        masks="{masks2d}"
        masks_visualization_topic="{masks_visualization_topic}"
        opacity="0.500000"
        bounding_box_detection_class="{text_prompt}"
      />
    </Control>
  </BehaviorTree>
  <TreeNodesModel>
    <SubTree ID="Segment Image from No Negative Text Prompt Subtree">
      <MetadataFields>
        <Metadata runnable="false" />
        <Metadata subcategory="Perception - ML" />
      </MetadataFields>
      <inout_port name="confidence_threshold" default="0.5" />
      <inout_port
        name="decoder_model_path"
        default="models/sam3_decoder.onnx"
      />
      <inout_port
        name="encoder_model_path"
        default="models/sam3_vision_encoder.onnx"
      />
      <inout_port
        name="geometry_encoder_model_path"
        default="models/sam3_geometry_encoder.onnx"
      />
      <inout_port name="image_topic_name" default="{image_topic_name}" />
      <inout_port
        name="masks_visualization_topic"
        default="/masks_visualization"
      />
      <inout_port name="masks2d" default="{masks2d}" />
      <inout_port name="model_package" default="moveit_pro_sam3" />
      <inout_port
        name="text_encoder_model_path"
        default="models/sam3_text_encoder.onnx"
      />
      <inout_port name="text_prompt" default="{text_prompt}" />
    </SubTree>
  </TreeNodesModel>
</root>
