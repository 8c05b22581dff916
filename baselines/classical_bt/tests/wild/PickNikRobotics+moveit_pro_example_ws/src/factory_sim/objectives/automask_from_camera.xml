<?xml version="1.0" encoding="UTF-8" ?>
<root BTCPP_format="4" main_tree_to_execute="Automask from Camera">
  <BehaviorTree
    ID="Automask from Camera"
    _description="Runs automask on image from camera"
    _favorite="false"
  >
    <Control ID="Sequence" name="TopLevelSequence">
      <Action
        ID="GetImage"
        message_out="{image}"
        publisher_timeout_sec="5.000000"
        message_timeout_sec="5.000000"
        topic_name="/bin_camera_left/color"
      />
      <Action
        ID="GetMasks2DAutomask"
        grid_size="11"
        image="{image}"
        mask_count="{mask_count}"
        masks2d="{masks2d}"
        min_component_area="2000"
        nms_threshold="0.200000"
        score_threshold="0.8"
        decoder_model_path="models/sam2.1_decoder.onnx"
        encoder_model_path="models/sam2.1_hiera_l_image_encoder.onnx"
        prompt_encoder_model_path="models/sam2.1_prompt_encoder.onnx"
        model_package="factory_sim"
      />
      <Action
        ID="PublishMask2D"
        masks="{masks2d}"
        masks_visualization_topic="/masks_visualization"
        image="{image}"
        opacity="0.500000"
        bounding_box_detection_class="mask"
      />
    </Control>
  </BehaviorTree>
  <TreeNodesModel>
    <SubTree ID="Automask from Camera">
      <MetadataFields>
        <Metadata
          description="Takes pictures from two different perspectives and runs automask on each using a loop"
        />
        <Metadata runnable="true" />
        <Metadata subcategory="Perception - ML" />
      </MetadataFields>
    </SubTree>
  </TreeNodesModel>
</root>
