<?xml version="1.0" encoding="UTF-8" ?>
<root BTCPP_format="4" main_tree_to_execute="Sort Blocks">
  <BehaviorTree
    ID="Sort Blocks"
    _description="Clears colored blocks off the table by color, right arm for red and left for green. A CLIPSeg no-masks error is expected when a color runs out of blocks."
    _favorite="true"
  >
    <Control ID="Sequence">
      <Action
        ID="LogMessage"
        log_level="warn"
        message="Work in progress. The robot may miss blocks. Enable 'info' logs to see cycle time"
      />
      <Decorator ID="ForceSuccess">
        <Decorator ID="KeepRunningUntilFailure">
          <Control ID="Fallback">
            <Control ID="Sequence">
              <Action ID="BiasedCoinFlip" success_probability="0.500000" />
              <Action ID="StopwatchBegin" timepoint="{timepoint_right}" />
              <SubTree
                ID="Find Red Block"
                _collapsed="false"
                object_centroid="{object_centroid}"
              />
              <Action
                ID="TransformPose"
                input_pose="{object_centroid}"
                output_pose="{object_centroid}"
                translation_xyz="0;0;-0.1"
              />
              <Control ID="Sequence">
                <SubTree ID="Open Right Gripper" _collapsed="true" />
                <Action
                  ID="InitializeMTCTask"
                  task="{mtc_task}"
                  timeout="-1.000000"
                  task_id="right_grasp_task"
                />
                <Action ID="SetupMTCCurrentState" task="{mtc_task}" />
                <Action
                  ID="SetupMTCPlanToPose"
                  acceleration_scale_factor="1.000000"
                  ik_frame="right_fr3_hand_tcp"
                  link_padding="0.000000"
                  max_iterations="5000"
                  monitored_stage="current state"
                  planning_group_name="right_manipulator"
                  target_pose="{object_centroid}"
                  task="{mtc_task}"
                  trajectory_sampling_rate="100"
                  velocity_scale_factor="1.000000"
                />
                <Action
                  ID="SetupMTCMoveAlongFrameAxis"
                  acceleration_scale="1.000000"
                  axis_frame="world"
                  axis_x="0.000000"
                  axis_y="0.000000"
                  axis_z="-1.000000"
                  hand_frame="right_fr3_hand_tcp"
                  ignore_environment_collisions="false"
                  max_distance="0.100000"
                  min_distance="0.100000"
                  planning_group_name="right_manipulator"
                  task="{mtc_task}"
                  velocity_scale="1.000000"
                />
                <Action
                  ID="PlanMTCTask"
                  solution="{mtc_solution}"
                  task="{mtc_task}"
                />
                <SubTree
                  ID="Execute MTC Solution"
                  controller_names="right_joint_trajectory_admittance_controller"
                  controller_action_name="/right_joint_trajectory_admittance_controller/follow_joint_trajectory"
                  solution="{mtc_solution}"
                />
                <Action ID="WaitForDuration" delay_duration="1.0" />
                <SubTree ID="Close Right Gripper" _collapsed="true" />
                <Action
                  ID="InitializeMTCTask"
                  task="{mtc_task}"
                  timeout="-1.000000"
                  task_id="right_place_task"
                />
                <Action ID="SetupMTCCurrentState" task="{mtc_task}" />
                <Action
                  ID="RetrieveWaypoint"
                  joint_group_name="right_manipulator"
                  waypoint_joint_state="{target_joint_state}"
                  waypoint_name="Place Right"
                />
                <Action
                  ID="SetupMTCMoveAlongFrameAxis"
                  acceleration_scale="1.000000"
                  axis_frame="world"
                  axis_x="0.000000"
                  axis_y="0.000000"
                  axis_z="1.000000"
                  hand_frame="right_fr3_hand_tcp"
                  ignore_environment_collisions="false"
                  max_distance="0.1"
                  min_distance="0.100000"
                  planning_group_name="right_manipulator"
                  task="{mtc_task}"
                  velocity_scale="1.000000"
                />
                <Action
                  ID="SetupMTCPlanToRobotState"
                  acceleration_scale_factor="1.000000"
                  joint_state="{target_joint_state}"
                  link_padding="0.000000"
                  max_iterations="5000"
                  planning_group_name="right_manipulator"
                  task="{mtc_task}"
                  trajectory_sampling_rate="100"
                  velocity_scale_factor="1.000000"
                />
                <Action
                  ID="PlanMTCTask"
                  solution="{mtc_solution}"
                  task="{mtc_task}"
                />
                <SubTree
                  ID="Execute MTC Solution"
                  controller_names="right_joint_trajectory_admittance_controller"
                  controller_action_name="/right_joint_trajectory_admittance_controller/follow_joint_trajectory"
                  solution="{mtc_solution}"
                />
                <SubTree ID="Open Right Gripper" _collapsed="true" />
                <SubTree
                  ID="Move to Waypoint"
                  _collapsed="true"
                  controller_action_server="/joint_trajectory_admittance_controller/follow_joint_trajectory"
                  controller_names="joint_trajectory_admittance_controller"
                  joint_group_name="manipulator"
                  waypoint_name="Home"
                />
              </Control>
              <Action ID="StopwatchEnd" timepoint="{timepoint_right}" />
            </Control>
            <Control ID="Sequence">
              <Action ID="StopwatchBegin" timepoint="{timepoint_left}" />
              <SubTree
                ID="Find Green Block"
                _collapsed="true"
                object_centroid="{object_centroid}"
              />
              <Action
                ID="TransformPose"
                input_pose="{object_centroid}"
                output_pose="{object_centroid}"
                translation_xyz="0;0;-0.1"
              />
              <Control ID="Sequence">
                <SubTree ID="Open Left Gripper" _collapsed="true" />
                <Action
                  ID="InitializeMTCTask"
                  task="{mtc_task}"
                  timeout="-1.000000"
                  task_id="left_grasp_task"
                />
                <Action ID="SetupMTCCurrentState" task="{mtc_task}" />
                <Action
                  ID="SetupMTCPlanToPose"
                  acceleration_scale_factor="1.000000"
                  ik_frame="left_fr3_hand_tcp"
                  link_padding="0.000000"
                  max_iterations="5000"
                  monitored_stage="current state"
                  planning_group_name="left_manipulator"
                  target_pose="{object_centroid}"
                  task="{mtc_task}"
                  trajectory_sampling_rate="100"
                  velocity_scale_factor="1.000000"
                />
                <Action
                  ID="SetupMTCMoveAlongFrameAxis"
                  acceleration_scale="1.000000"
                  axis_frame="world"
                  axis_x="0.000000"
                  axis_y="0.000000"
                  axis_z="-1.000000"
                  hand_frame="left_fr3_hand_tcp"
                  ignore_environment_collisions="false"
                  max_distance="0.1"
                  min_distance="0.100000"
                  planning_group_name="left_manipulator"
                  task="{mtc_task}"
                  velocity_scale="1.000000"
                />
                <Action
                  ID="PlanMTCTask"
                  solution="{mtc_solution}"
                  task="{mtc_task}"
                />
                <SubTree
                  ID="Execute MTC Solution"
                  solution="{mtc_solution}"
                  controller_names="left_joint_trajectory_admittance_controller"
                  controller_action_name="/left_joint_trajectory_admittance_controller/follow_joint_trajectory"
                />
                <Action ID="WaitForDuration" delay_duration="1.0" />
                <SubTree ID="Close Left Gripper" _collapsed="true" />
                <Action
                  ID="InitializeMTCTask"
                  task="{mtc_task}"
                  timeout="-1.000000"
                  task_id="left_place_task"
                />
                <Action
                  ID="RetrieveWaypoint"
                  joint_group_name="left_manipulator"
                  waypoint_joint_state="{target_joint_state}"
                  waypoint_name="Place Left"
                />
                <Action ID="SetupMTCCurrentState" task="{mtc_task}" />
                <Action
                  ID="SetupMTCMoveAlongFrameAxis"
                  acceleration_scale="1.000000"
                  axis_frame="world"
                  axis_x="0.000000"
                  axis_y="0.000000"
                  axis_z="1.000000"
                  hand_frame="left_fr3_hand_tcp"
                  ignore_environment_collisions="false"
                  max_distance="0.1"
                  min_distance="0.100000"
                  planning_group_name="left_manipulator"
                  task="{mtc_task}"
                  velocity_scale="1.000000"
                />
                <Action
                  ID="SetupMTCPlanToRobotState"
                  acceleration_scale_factor="1.000000"
                  joint_state="{target_joint_state}"
                  link_padding="0.000000"
                  max_iterations="5000"
                  planning_group_name="left_manipulator"
                  task="{mtc_task}"
                  trajectory_sampling_rate="100"
                  velocity_scale_factor="1.000000"
                />
                <Action
                  ID="PlanMTCTask"
                  solution="{mtc_solution}"
                  task="{mtc_task}"
                />
                <SubTree
                  ID="Execute MTC Solution"
                  solution="{mtc_solution}"
                  controller_names="left_joint_trajectory_admittance_controller"
                  controller_action_name="/left_joint_trajectory_admittance_controller/follow_joint_trajectory"
                />
                <SubTree ID="Open Left Gripper" _collapsed="true" />
                <SubTree
                  ID="Move to Waypoint"
                  _collapsed="true"
                  controller_action_server="/joint_trajectory_admittance_controller/follow_joint_trajectory"
                  controller_names="joint_trajectory_admittance_controller"
                  joint_group_name="manipulator"
                  waypoint_name="Home"
                />
              </Control>
              <Action ID="StopwatchEnd" timepoint="{timepoint_left}" />
            </Control>
          </Control>
        </Decorator>
      </Decorator>
    </Control>
  </BehaviorTree>
  <TreeNodesModel>
    <SubTree ID="Sort Blocks">
      <MetadataFields>
        <Metadata subcategory="Motion - Execute" />
        <Metadata runnable="true" />
      </MetadataFields>
    </SubTree>
  </TreeNodesModel>
</root>
