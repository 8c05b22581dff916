<?xml version="1.0" encoding="UTF-8" ?>
<root
  BTCPP_format="4"
  main_tree_to_execute="Collect Parallel AprilTag Detection Data"
>
  <!--//////////-->
  <BehaviorTree
    ID="Collect Parallel AprilTag Detection Data"
    _description=""
    _favorite="true"
  >
    <Control ID="Sequence" name="TopLevelSequence">
      <SubTree ID="Move to Waypoint" _collapsed="true" waypoint_name="Home" />
      <Action ID="Script" code="run_counter := 0" />
      <Decorator ID="Repeat" num_cycles="10">
        <Control ID="Sequence">
          <Action ID="Script" code="run_counter += 1" />
          <SubTree
            ID="Move To and Detect Tag 0"
            _collapsed="true"
            run_counter="{run_counter}"
            tag_name="tag1"
            tag_size="0.48"
          />
          <SubTree
            ID="Move To and Detect Tag 0"
            _collapsed="true"
            run_counter="{run_counter}"
            tag_name="tag2"
            tag_size="0.32"
          />
          <SubTree
            ID="Move To and Detect Tag 0"
            _collapsed="true"
            run_counter="{run_counter}"
            tag_name="tag3"
            tag_size="0.24"
          />
          <SubTree
            ID="Move To and Detect Tag 0"
            _collapsed="true"
            run_counter="{run_counter}"
            tag_name="tag4"
            tag_size="0.16"
          />
          <SubTree
            ID="Move To and Detect Tag 0"
            _collapsed="true"
            run_counter="{run_counter}"
            tag_name="tag5"
            tag_size="0.12"
          />
          <SubTree
            ID="Move To and Detect Tag 0"
            _collapsed="true"
            run_counter="{run_counter}"
            tag_name="tag6"
            tag_size="0.08"
          />
        </Control>
      </Decorator>
    </Control>
  </BehaviorTree>
  <TreeNodesModel>
    <SubTree ID="AprilTag Detection Testing 0">
      <MetadataFields>
        <Metadata runnable="true" />
        <Metadata subcategory="AprilTag Detection Analysis" />
      </MetadataFields>
    </SubTree>
  </TreeNodesModel>
</root>
