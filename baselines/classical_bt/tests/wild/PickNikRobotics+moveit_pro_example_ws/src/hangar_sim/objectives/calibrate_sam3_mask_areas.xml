<?xml version="1.0" encoding="UTF-8" ?>
<root BTCPP_format="4" main_tree_to_execute="Calibrate SAM3 Mask Areas">
  <!--
    Diagnostic Objective for tuning FilterMasks2DByArea thresholds.

    Grabs the current wrist camera image, runs SAM3 with the prompt and
    confidence threshold below, then steps through every detected mask one
    at a time: each tick overwrites /masks_visualization with a single mask
    labeled by its pixel area (e.g. "area=8500 px"), waits 1.5 seconds, then
    moves on to the next. Also logs all areas in order so you can pause and
    correlate them.

    Use the values you see to pick min_area / max_area in the production
    pipeline (move_boxes_to_loading_zone_from_waypoint.xml). Move the robot
    to the waypoint you want to calibrate against (e.g. View Boxes) before
    running.

    Edit text_prompt and confidence_threshold in the Script at the top to
    match the values you're tuning for. Edit delay_duration on the
    WaitForDuration node to slow down or speed up the cycle.
  -->
  <BehaviorTree
    ID="Calibrate SAM3 Mask Areas"
    _description="Runs SAM3 segmentation on the current wrist camera image, then cycles /masks_visualization through each detected mask labeled with its pixel area. Use to pick FilterMasks2DByArea thresholds."
    _favorite="false"
  >
    <Control ID="Sequence" name="TopLevelSequence">
      <Action
        ID="Script"
        code="prompt := 'a single small orange cube box'; threshold := 0.25"
      />
      <Action
        ID="GetImage"
        topic_name="/wrist_camera/color"
        message_out="{image}"
        message_timeout_sec="5.000000"
        publisher_timeout_sec="5.000000"
      />
      <Action
        ID="GetMasks2DFromExemplar"
        model_package="moveit_pro_sam3"
        encoder_model_path="models/sam3_vision_encoder.onnx"
        decoder_model_path="models/sam3_decoder.onnx"
        geometry_encoder_model_path="models/sam3_geometry_encoder.onnx"
        text_encoder_model_path="models/sam3_text_encoder.onnx"
        confidence_threshold="{threshold}"
        target_image="{image}"
        text_prompt="{prompt}"
        masks2d="{masks2d}"
        mask_count="{mask_count}"
      />
      <Action
        ID="Script"
        code="header := &quot;SAM3 prompt=&quot;..prompt..&quot; threshold=&quot;..threshold..&quot; returned &quot;..mask_count..&quot; masks. Cycling visualization...&quot;"
      />
      <Action ID="LogMessage" message="{header}" log_level="info" />
      <Decorator ID="ForEach" vector_in="{masks2d}" index="{idx}" out="{mask}">
        <Control ID="Sequence">
          <Action
            ID="GetMask2DProperties"
            mask="{mask}"
            width="{w}"
            height="{h}"
            area="{area}"
          />
          <!--
            Build a single-mask vector containing only the current ForEach
            element, then publish it with a single-element label string. This
            avoids the multi-label string accumulator (which BTCPP4 tinyscript
            can't build via self-referential ..-concat) by leaning on the
            per-tick PublishMask2D pattern from
            src/factory_sim/objectives/automask_camera_iterate_masks.xml.
          -->
          <SubTree ID="CreateVector" _collapsed="true" vector="{one_mask}" />
          <SubTree
            ID="AddToVector"
            _collapsed="true"
            element="{mask}"
            input_vector="{one_mask}"
            output_vector="{one_mask}"
          />
          <Action
            ID="Script"
            code="mask_label := &quot;area=&quot;..area..&quot; px&quot;"
          />
          <Action
            ID="PublishMask2D"
            image="{image}"
            masks="{one_mask}"
            masks_visualization_topic="/masks_visualization"
            opacity="0.500000"
            bounding_box_labels="{mask_label}"
          />
          <Action
            ID="Script"
            code="line := &quot;  mask&quot;..idx..&quot;: area=&quot;..area..&quot; px bbox=&quot;..w..&quot;x&quot;..h"
          />
          <Action ID="LogMessage" message="{line}" log_level="info" />
          <Action ID="WaitForDuration" delay_duration="1.5" />
        </Control>
      </Decorator>
    </Control>
  </BehaviorTree>
  <TreeNodesModel>
    <SubTree ID="Calibrate SAM3 Mask Areas">
      <MetadataFields>
        <Metadata runnable="true" />
        <Metadata subcategory="Application - ML (GPU Recommended)" />
      </MetadataFields>
    </SubTree>
  </TreeNodesModel>
</root>
