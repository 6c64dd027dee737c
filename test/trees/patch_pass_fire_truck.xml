<?xml version="1.0"?>
<!--
  A hand-written patch for the AgentPatch slot of the baseline tree on fire_truck_blockage:
  back off the truck to make room, allow the oncoming lane, wait until it is clear, pass the
  truck in it, return to the ego lane and drive legally again. The baseline then continues
  to the goal.
-->
<root BTCPP_format="4" main_tree_to_execute="AgentPatch">
  <BehaviorTree ID="AgentPatch">
    <Sequence name="PassBlockage">
      <BackUp backup_dist="8.0" backup_speed="1.5" time_allowance="15.0"/>
      <SetLanePolicy policy="allow_oncoming"/>
      <RetryUntilSuccessful num_attempts="30">
        <Fallback name="WaitForClearLane">
          <IsLaneClear lane="oncoming" distance_ahead="50.0" distance_behind="5.0"/>
          <ForceFailure>
            <Wait wait_duration="1.0"/>
          </ForceFailure>
        </Fallback>
      </RetryUntilSuccessful>
      <ChangeLane lane="oncoming" distance="25.0"/>
      <DriveOnHeading dist_to_travel="10.0" speed="4.0" time_allowance="10.0"/>
      <ChangeLane lane="ego" distance="20.0"/>
      <SetLanePolicy policy="keep_lane"/>
    </Sequence>
  </BehaviorTree>
</root>
