<?xml version="1.0" encoding="UTF-8" ?>
<root BTCPP_format="4" main_tree_to_execute="Request Teleoperation">
  <!--The integer value used here for teleoperation mode comes from the moveit_studio_sdk_msgs/TeleoperationMode ROS message.-->
  <BehaviorTree
    ID="Request Teleoperation"
    _description="Handles the different variations of teleoperation from the web UI, with the option of interactive user prompts and choosing the initial mode. Should be used as a subtree with port remapping as part of an another Objective."
    _favorite="false"
    _hardcoded="false"
  >
    <Control ID="Sequence">
      <Action ID="Script" code="teleop_mode := 0" />
      <Control ID="Parallel" success_count="1" failure_count="1">
        <Action
          ID="DoTeleoperateAction"
          enable_user_interaction="{enable_user_interaction}"
          user_interaction_prompt="{user_interaction_prompt}"
          initial_teleop_mode="{initial_teleop_mode}"
          current_teleop_mode="{teleop_mode}"
          planning_groups="{planning_groups}"
          controllers="{controllers}"
          skip_collision_checks="{skip_collision_checks}"
          tip_links="{tip_links}"
        />
        <Decorator ID="KeepRunningUntilFailure">
          <Control ID="Sequence">
            <!--Closing and opening the gripper-->
            <Decorator ID="ForceSuccess" _skipIf="teleop_mode != 7">
              <SubTree ID="Close Gripper" />
            </Decorator>
            <Decorator ID="ForceSuccess" _skipIf="teleop_mode != 6">
              <SubTree ID="Open Gripper" />
            </Decorator>
            <!--Joint sliders interpolate to joint state-->
            <Decorator ID="ForceSuccess" _while="teleop_mode == 5">
              <Control ID="Sequence">
                <Control ID="Fallback" name="root">
                  <Control ID="Sequence">
                    <Action
                      ID="RetrieveRobotStateParameter"
                      timeout_sec="-1"
                      joint_state="{target_joint_state}"
                    />
                    <SubTree
                      ID="Interpolate to Joint State"
                      _collapsed="false"
                      target_joint_state="{target_joint_state}"
                      controller_names="joint_trajectory_controller"
                      controller_action_server="/joint_trajectory_controller/follow_joint_trajectory"
                      execution_pipeline="jtc"
                    />
                    <Action
                      ID="PublishEmpty"
                      topic="/studio_ui/motion_ended"
                      queue_size="1"
                      use_best_effort="false"
                    />
                  </Control>
                  <Control ID="Sequence">
                    <Action
                      ID="PublishEmpty"
                      topic="/studio_ui/motion_ended"
                      queue_size="1"
                      use_best_effort="false"
                    />
                    <Action ID="AlwaysFailure" />
                  </Control>
                </Control>
              </Control>
            </Decorator>
            <!--Interactive markers move to pose-->
            <Decorator ID="ForceSuccess" _while="teleop_mode == 4">
              <Control ID="Sequence">
                <Control ID="Fallback" name="root">
                  <Control ID="Sequence">
                    <Action
                      ID="RetrievePoseParameter"
                      timeout_sec="-1"
                      pose="{target_pose}"
                    />
                    <Decorator
                      ID="ForEach"
                      index="{index}"
                      out="{planning_group}"
                      vector_in="{planning_groups}"
                    >
                      <Action ID="AlwaysSuccess" />
                    </Decorator>
                    <Decorator
                      ID="ForEach"
                      index="{index}"
                      out="{tip_link}"
                      vector_in="{tip_links}"
                    >
                      <Action ID="AlwaysSuccess" />
                    </Decorator>
                    <SubTree
                      ID="Move to Pose (JTC)"
                      _collapsed="false"
                      target_pose="{target_pose}"
                      link_padding="0.0"
                      planning_group_name="{planning_group}"
                      ik_frame="{tip_link}"
                      require_user_approval="true"
                    />
                    <Action
                      ID="PublishEmpty"
                      topic="/studio_ui/motion_ended"
                      queue_size="1"
                      use_best_effort="false"
                    />
                  </Control>
                  <Control ID="Sequence">
                    <Action
                      ID="PublishEmpty"
                      topic="/studio_ui/motion_ended"
                      queue_size="1"
                      use_best_effort="false"
                    />
                    <Action ID="AlwaysFailure" />
                  </Control>
                </Control>
              </Control>
            </Decorator>
            <!--Waypoint buttons move to joint state-->
            <Decorator ID="ForceSuccess" _while="teleop_mode == 3">
              <Control ID="Sequence">
                <Control ID="Fallback" name="root">
                  <Control ID="Sequence">
                    <Action
                      ID="RetrieveRobotStateParameter"
                      timeout_sec="-1"
                      joint_state="{target_joint_state}"
                    />
                    <SubTree
                      ID="Move to Joint State"
                      _collapsed="false"
                      target_joint_state="{target_joint_state}"
                      acceleration_scale_factor="1.0"
                      controller_action_server="/joint_trajectory_controller/follow_joint_trajectory"
                      controller_names="joint_trajectory_controller;platform_velocity_controller"
                      joint_group_name="manipulator"
                      link_padding="0.0"
                      velocity_scale_factor="1.0"
                      seed="0"
                      execution_pipeline="jtc"
                    />
                    <Action
                      ID="PublishEmpty"
                      topic="/studio_ui/motion_ended"
                      queue_size="1"
                      use_best_effort="false"
                    />
                  </Control>
                  <Control ID="Sequence">
                    <Action
                      ID="PublishEmpty"
                      topic="/studio_ui/motion_ended"
                      queue_size="1"
                      use_best_effort="false"
                    />
                    <Action ID="AlwaysFailure" />
                  </Control>
                </Control>
              </Control>
            </Decorator>
            <!--Cartesian and joint jogging-->
            <Control ID="Sequence" _while="teleop_mode == 2">
              <Decorator ID="Repeat" num_cycles="-1">
                <Control ID="Sequence">
                  <Action
                    ID="SwitchController"
                    activate_controllers="{controllers}"
                    deactivate_controllers="platform_velocity_controller_nav2"
                  />
                  <Decorator ID="ForceSuccess">
                    <Action
                      ID="PoseJog"
                      controller_names="{controllers}"
                      link_padding="0.0"
                      planning_group_names="{planning_groups}"
                      stop_safety_factor="1.500000"
                      include_octomap="false"
                    />
                  </Decorator>
                </Control>
              </Decorator>
            </Control>
            <Control ID="Sequence" _while="teleop_mode == 1">
              <Decorator ID="Repeat" num_cycles="-1">
                <Control ID="Sequence">
                  <Action
                    ID="SwitchController"
                    activate_controllers="{controllers}"
                    deactivate_controllers="platform_velocity_controller_nav2"
                  />

                  <Decorator ID="ForceSuccess">
                    <Decorator ID="Repeat" num_cycles="-1">
                      <Control
                        ID="Parallel"
                        success_count="1"
                        failure_count="1"
                      >
                        <Decorator ID="KeepRunningUntilFailure">
                          <Action
                            ID="GetElementOfVector"
                            vector_in="{controllers}"
                            index="0"
                            element="{first_controller}"
                          />
                        </Decorator>

                        <Action
                          ID="JointJog"
                          controller_name="{first_controller}"
                          link_padding="0.00000"
                          stop_safety_factor="1.500000"
                          skip_collision_checks="{skip_collision_checks}"
                        />
                      </Control>
                    </Decorator>
                  </Decorator>
                </Control>
              </Decorator>
            </Control>
          </Control>
        </Decorator>
      </Control>
    </Control>
  </BehaviorTree>
  <TreeNodesModel>
    <SubTree ID="Request Teleoperation">
      <inout_port name="enable_user_interaction" default="false" />
      <inout_port name="user_interaction_prompt" default="" />
      <inout_port name="initial_teleop_mode" default="3" />
      <MetadataFields>
        <Metadata subcategory="User Input" />
        <Metadata runnable="false" />
      </MetadataFields>
    </SubTree>
  </TreeNodesModel>
</root>
