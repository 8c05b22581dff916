<?xml version="1.0" encoding="UTF-8" ?>
<root
  BTCPP_format="4"
  main_tree_to_execute="Plan And Execute With Orientation Samples"
>
  <!--//////////-->
  <BehaviorTree
    ID="Plan And Execute With Orientation Samples"
    _description="Free space plan to an approach pose then Cartesian plan to a target pose with tool frame z-axis variations. This will increase planning success if your tool does not have a continuous z-axis."
  >
    <Control ID="Sequence" name="">
      <Control
        ID="Sequence"
        name="Create array of poses incrementing z rotation"
      >
        <Action
          ID="ResetPoseStampedVector"
          vector="{approach_candidate_pose_vector}"
        />
        <Action
          ID="TransformPose"
          input_pose="{target_pose}"
          output_pose="{approach_pose}"
          quaternion_xyzw="0;0;0;1"
          translation_xyz="0;0;-0.1"
        />
        <!--Use a script with a pose counter so we can give a unique name to each marker (allowing multiple poses to be visualized)-->
        <Action ID="Script" code="approach_count := 0" />
        <Action
          ID="VisualizePose"
          marker_lifetime="0.000000"
          marker_name="{approach_count}"
          marker_size="0.100000"
          pose="{approach_pose}"
        />
        <Action
          ID="PushBackVector"
          input_vector="{approach_candidate_pose_vector}"
          element="{approach_pose}"
          output_vector="{approach_candidate_pose_vector}"
        />
        <Decorator ID="Repeat" num_cycles="7">
          <Control ID="Sequence" name="">
            <Action
              ID="TransformPose"
              input_pose="{approach_pose}"
              output_pose="{approach_pose}"
              quaternion_xyzw="0; 0; 0.3826834; 0.9238795"
              translation_xyz="0;0;0"
            />
            <Action
              ID="PushBackVector"
              input_vector="{approach_candidate_pose_vector}"
              element="{approach_pose}"
              output_vector="{approach_candidate_pose_vector}"
            />
            <Action ID="Script" code="approach_count += 1" />
            <Action
              ID="VisualizePose"
              marker_lifetime="0.000000"
              marker_name="{approach_count}"
              marker_size="0.100000"
              pose="{approach_pose}"
            />
          </Control>
        </Decorator>
      </Control>
      <Control ID="Sequence" name="Plan to approach then target">
        <Action
          ID="InitializeMTCTask"
          task_id="move_to_pose"
          task="{mtc_task}"
          timeout="-1.000000"
        />
        <Action ID="SetupMTCCurrentState" task="{mtc_task}" />
        <Action
          ID="SetupMTCConnectWithProRRT"
          acceleration_scale_factor="1.000000"
          link_padding="0.000000"
          max_iterations="5000"
          planning_group_name="manipulator"
          seed="0"
          task="{mtc_task}"
          trajectory_sampling_rate="100"
          velocity_scale_factor="1.000000"
        />
        <Action
          ID="SetupMTCBatchPoseIK"
          end_effector_group="{end_effector_joint_group}"
          end_effector_link="{ik_frame}"
          ik_group="manipulator"
          ik_timeout_s="0.01"
          max_ik_solutions="1"
          monitored_stage="current state"
          target_poses="{approach_candidate_pose_vector}"
          task="{mtc_task}"
        />
        <Action
          ID="SetupMTCMoveAlongFrameAxis"
          acceleration_scale="1.000000"
          axis_frame="{ik_frame}"
          axis_x="0.000000"
          axis_y="0.000000"
          axis_z="1.000000"
          hand_frame="{ik_frame}"
          ignore_environment_collisions="true"
          max_distance="{approach_distance}"
          min_distance="{approach_distance}"
          planning_group_name="{joint_group_name}"
          task="{mtc_task}"
          velocity_scale="1.000000"
        />
        <Decorator
          ID="ForceSuccess"
          name="Do not terminate on planning failure or skipped execution"
        >
          <Control
            ID="IfThenElse"
            name="If we are able to plan a path, optionally execute it"
          >
            <Control ID="Sequence" name="Plan">
              <Action
                ID="PlanMTCTask"
                task="{mtc_task}"
                solution="{mtc_solution}"
              />
            </Control>
            <Control
              ID="Sequence"
              name="Optionally execute trajectory and return to start joint state"
            >
              <Action
                ID="WaitForMTCSolutionApproval"
                solution="{mtc_solution}"
                cartesian_path_links="tool0"
              />
              <Decorator
                ID="Precondition"
                else="SUCCESS"
                if="execute_trajectories == &quot;true&quot;"
              >
                <Control ID="Sequence">
                  <SubTree
                    ID="Execute MTC Solution"
                    controller_names="{controller_names}"
                    solution="{mtc_solution}"
                  />
                  <SubTree
                    ID="Move to Joint State"
                    _collapsed="false"
                    target_joint_state="{starting_joint_state}"
                    controller_action_server="{controller_action_server}"
                    controller_names="{controller_names}"
                    joint_group_name="{joint_group_name}"
                  />
                </Control>
              </Decorator>
            </Control>
            <Control
              ID="IfThenElse"
              name="Notify of planning failure and pause for inspection"
            >
              <Action
                ID="LogMessage"
                log_level="info"
                message="Pausing. Unable to plan to reachability pose. Press Resume when ready."
              />
              <Action
                ID="BreakpointSubscriber"
                breakpoint_topic="/moveit_pro_breakpoint"
              />
            </Control>
          </Control>
        </Decorator>
      </Control>
    </Control>
  </BehaviorTree>
  <TreeNodesModel>
    <SubTree ID="Plan And Execute With Orientation Samples">
      <MetadataFields>
        <Metadata runnable="false" />
        <Metadata subcategory="Motion - Execution" />
      </MetadataFields>
      <inout_port name="approach_distance" default="{approach_distance}" />
      <inout_port name="approach_pose" default="{approach_pose}" />
      <inout_port
        name="controller_action_server"
        default="{controller_action_server}"
      />
      <inout_port name="controller_names" default="{controller_names}" />
      <inout_port name="end_effector_joint_group" default="{fanuc_ee}" />
      <inout_port
        name="execute_trajectories"
        default="{execute_trajectories}"
      />
      <inout_port name="ik_frame" default="{ik_frame}" />
      <inout_port name="joint_group_name" default="{joint_group_name}" />
      <inout_port
        name="starting_joint_state"
        default="{starting_joint_state}"
      />
      <inout_port name="target_pose" default="{target_pose}" />
    </SubTree>
  </TreeNodesModel>
</root>
