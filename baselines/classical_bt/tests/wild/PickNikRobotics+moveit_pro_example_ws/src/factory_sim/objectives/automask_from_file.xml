<?xml version="1.0" encoding="UTF-8" ?>
<root BTCPP_format="4" main_tree_to_execute="Automask from File">
  <BehaviorTree
    ID="Automask from File"
    _description="Runs automask on image of coffee cup from file."
    _favorite="false"
  >
    <Control ID="Sequence" name="TopLevelSequence">
      <Action
        ID="LoadImageFromFile"
        frame_id="camera"
        image="{image}"
        file_path="~/user_ws/src/factory_sim/objectives/coffee_cup1.png"
      />
      <Action
        ID="GetMasks2DAutomask"
        grid_size="11"
        image="{image}"
        mask_count="{mask_count}"
        masks2d="{masks2d}"
        score_threshold="0.500000"
        decoder_model_path="models/sam2.1_decoder.onnx"
        encoder_model_path="models/sam2.1_hiera_l_image_encoder.onnx"
        prompt_encoder_model_path="models/sam2.1_prompt_encoder.onnx"
        model_package="factory_sim"
        nms_threshold="0.3"
        min_component_area="200"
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
    <SubTree ID="Automask from File">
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
