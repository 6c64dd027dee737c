<root BTCPP_format="4" main_tree_to_execute="Controls">
  <BehaviorTree ID="Controls">
    <SequenceWithMemory>
      <IfThenElse><IsClear/><AlwaysSuccess/><AlwaysFailure/></IfThenElse>
      <WhileDoElse><IsClear/><Count value="1"/><Count value="-1"/></WhileDoElse>
      <Switch2 variable="{mode}" case_1="keep_lane" case_2="2"><AlwaysSuccess/><AlwaysSuccess/><AlwaysFailure/></Switch2>
      <PipelineSequence><AlwaysSuccess/><ReactiveFallback><IsClear/><AlwaysFailure/></ReactiveFallback></PipelineSequence>
      <RecoveryNode number_of_retries="2"><AlwaysFailure/><RoundRobin><AlwaysFailure/><AlwaysSuccess/></RoundRobin></RecoveryNode>
      <Action ID="Drive" goal="0;0;0"/>
    </SequenceWithMemory>
  </BehaviorTree>
  <TreeNodesModel><Action ID="Drive"><input_port name="goal" type="Pose2D"/></Action></TreeNodesModel>
</root>
