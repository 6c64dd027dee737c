<root BTCPP_format="4" main_tree_to_execute="MainTree">
  <BehaviorTree ID="MainTree">
    <Sequence name="Main">
      <Script code="speed := 2.5; tries := 0"/>
      <SubTree ID="Slot" _autoremap="true"/>
      <SubTree ID="Helper" target="{goal}" out="{result}" literal="3"/>
    </Sequence>
  </BehaviorTree>
  <BehaviorTree ID="Slot">
    <ReactiveSequence>
      <IsClear/>
      <Drive goal="1;2;0.5" speed="{speed}" policy="allow_oncoming" progress="{progress}"/>
    </ReactiveSequence>
  </BehaviorTree>
  <BehaviorTree ID="Helper">
    <Fallback>
      <ScriptCondition code="literal == 3 &amp;&amp; target != ''"/>
      <SetBlackboard output_key="out" value="{target}"/>
    </Fallback>
  </BehaviorTree>
</root>
