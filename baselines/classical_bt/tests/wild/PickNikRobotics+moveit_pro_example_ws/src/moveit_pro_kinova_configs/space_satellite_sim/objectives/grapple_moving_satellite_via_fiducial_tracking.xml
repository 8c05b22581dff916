<?xml version="1.0" encoding="UTF-8" ?>
<root
  BTCPP_format="4"
  main_tree_to_execute="Grapple Moving Satellite via Fiducial Tracking"
>
  <BehaviorTree
    ID="Grapple Moving Satellite via Fiducial Tracking"
    _description="Track and grapple satellite using state estimation of target April tags. Initiate satellite motion or reset position with Key 1 in the MuJoCo viewer."
    _favorite="true"
  >
    <Control ID="Sequence" name="TopLevelSequence">
      <SubTree ID="Open Gripper" _collapsed="true" />
      <SubTree
        ID="Move to Waypoint"
        _collapsed="true"
        waypoint_name="View Tag"
        acceleration_scale_factor="1.0"
        controller_action_server="/joint_trajectory_admittance_controller/follow_joint_trajectory"
        controller_names="joint_trajectory_admittance_controller"
        execution_pipeline="jtac"
        joint_group_name="manipulator"
        link_padding="0.01"
        seed="0"
        velocity_scale_factor="1.0"
      />
      <Action
        ID="SwitchController"
        activate_controllers="velocity_force_controller"
        activate_asap="true"
        automatic_deactivation="true"
        controller_list_action_name="/controller_manager/list_controllers"
        controller_switch_action_name="/controller_manager/switch_controller"
        strictness="1"
        timeout="-1.000000"
        automatic_activation="true"
        deactivate_controllers=""
      />
      <Action
        ID="CreatePoseStamped"
        name="target pose offset"
        pose_stamped="{target_pose_offset}"
        orientation_xyzw="-0.7071068;0.7071068;0;0"
        position_xyz="0.0;0.0;0.2"
        reference_frame="world"
      />
      <Action
        ID="CreateWrenchStamped"
        name="Always 0, not using Force"
        torque_xyz="0.0;0.0;0.0"
        force_xyz="0.0;0.0;0.0"
        wrench_stamped="{desired_wrench}"
        reference_frame="world"
      />
      <Action
        ID="CreateTwistStamped"
        name="Init 0 Pose (until FF-VFC outputs)"
        angular_velocity_xyz="0;0;0"
        linear_velocity_xyz="0;0;0"
        twist_stamped="{desired_twist}"
        reference_frame="world"
      />
      <!--Seed the unstamped {twist}/{wrench} blackboard keys before the Parallel so
          PublishVelocityForceCommand sees values on its first tick. The compute loop below
          re-unpacks {twist} each cycle as ComputeVelocityToAlignWithTarget refreshes
          {desired_twist}; {desired_wrench} is static so the seed unpack is sufficient.-->
      <Action
        ID="UnpackTwistStampedMessage"
        name="UnpackTwistStampedMessage"
        twist="{twist}"
        header="{header}"
        twist_stamped="{desired_twist}"
      />
      <Action
        ID="UnpackWrenchStampedMessage"
        name="UnpackWrenchStampedMessage"
        wrench="{wrench}"
        header="{header}"
        wrench_stamped="{desired_wrench}"
      />
      <Action
        ID="ResetMujocoKeyframe"
        response_timeout="10.000000"
        wait_for_server_available_timeout="3.000000"
        keyframe_name="moving_target_satellite"
      />
      <Control ID="Parallel" failure_count="1" success_count="1">
        <Decorator ID="KeepRunningUntilFailure">
          <Action
            ID="GetOdom"
            odometry_topic_name="odom_filtered"
            odometry_pose="{odometry_pose}"
            subscribed_odometry="{subscribed_odometry}"
          />
        </Decorator>
        <Control ID="Sequence" name="TopLevelSequence">
          <Decorator ID="Repeat" num_cycles="-1">
            <Control ID="Sequence" name="TopLevelSequence">
              <Action
                ID="WaitForDuration"
                name="needed so agent doesn't crash"
                delay_duration="0.1"
              />
              <Action
                ID="VisualizePose"
                name="odom pose for debug"
                pose="{odometry_pose}"
                marker_name="odom_pose"
                marker_lifetime="0.000000"
                marker_size="0.100000"
                marker_text=""
              />
              <Action
                ID="ComputeVelocityToAlignWithTarget"
                output_control_velocity="{desired_twist}"
                proportional_gain_angular="0.5"
                proportional_gain_linear="0.4"
                end_effector_frame="grasp_link"
                target_motion_state="{subscribed_odometry}"
                target_pose_offset="{target_pose_offset}"
                output_pose_error="{error_pose}"
              />
              <Action
                ID="UnpackTwistStampedMessage"
                name="UnpackTwistStampedMessage"
                twist="{twist}"
                header="{header}"
                twist_stamped="{desired_twist}"
              />
            </Control>
          </Decorator>
        </Control>
        <Decorator ID="KeepRunningUntilFailure">
          <Action
            ID="PublishVelocityForceCommand"
            wrench_gain="0.1"
            velocity_controlled_axes="1;1;1;1;1;1"
            force_controlled_axes="0;0;0;0;0;0"
            publish_rate="10"
            twist="{twist}"
            velocity_force_controller_command_topic="/pose_jog/manipulator"
            wrench="{wrench}"
          />
        </Decorator>
        <Decorator ID="KeepRunningUntilFailure">
          <Action
            ID="PoseJog"
            controller_names="velocity_force_controller"
            link_padding="0.010000"
            planning_group_names="manipulator"
            stop_safety_factor="1.200000"
            include_octomap="false"
            skip_collision_checks="false"
          />
        </Decorator>
        <Control ID="Sequence" name="TopLevelSequence">
          <Action
            ID="WaitForDuration"
            name="Wait for {error_pose} to be created."
            delay_duration="0.2"
          />
          <Decorator ID="RetryUntilSuccessful" num_attempts="-1">
            <Control ID="Sequence">
              <Action
                ID="WaitForDuration"
                name="needed so agent doesn't crash"
                delay_duration="0.1"
              />
              <Action
                ID="IsPoseNearIdentity"
                pose="{error_pose}"
                position_tolerance="0.03"
                rotation_tolerance="0.2"
              />
            </Control>
          </Decorator>
          <Action
            ID="BreakpointSubscriber"
            breakpoint_topic="/moveit_pro_breakpoint"
            message="Approve satellite grappling"
          />
          <Action
            ID="CreatePoseStamped"
            reference_frame="world"
            pose_stamped="{target_pose_offset}"
            orientation_xyzw="-0.7071068;0.7071068;0;0"
            position_xyz="0;0;0.085"
          />
          <Decorator ID="RetryUntilSuccessful" num_attempts="-1">
            <Control ID="Sequence">
              <Action
                ID="WaitForDuration"
                name="needed so agent doesn't crash"
                delay_duration="0.1"
              />
              <Action
                ID="IsPoseNearIdentity"
                pose="{error_pose}"
                position_tolerance="0.02"
                rotation_tolerance="0.1"
              />
            </Control>
          </Decorator>
          <SubTree ID="Close Gripper" _collapsed="true" />
        </Control>
      </Control>
      <Action ID="LogMessage" log_level="info" message="'Mission complete'" />
    </Control>
  </BehaviorTree>
  <TreeNodesModel>
    <SubTree ID="Grapple Moving Satellite via Fiducial Tracking">
      <MetadataFields>
        <Metadata runnable="true" />
        <Metadata subcategory="Application - Advanced Examples" />
      </MetadataFields>
    </SubTree>
  </TreeNodesModel>
</root>
