<root BTCPP_format="4">
  <BehaviorTree ID="Decorated">
    <Parallel success_count="-1" failure_count="1">
      <RetryUntilSuccessful num_attempts="3">
        <Count value="2" _skipIf="tries > 5" _onFailure="tries += 1"/>
      </RetryUntilSuccessful>
      <Timeout msec="250"><Sleep msec="100"/></Timeout>
      <Delay delay_msec="50"><Inverter><AlwaysFailure/></Inverter></Delay>
      <RateController hz="5"><ForceSuccess><IsClear _while="true" _post="done := 1"/></ForceSuccess></RateController>
      <Repeat num_cycles="2"><KeepRunningUntilFailure><AlwaysFailure/></KeepRunningUntilFailure></Repeat>
      <RunOnce then_skip="false"><AlwaysSuccess _onSuccess="ok := 'yes'"/></RunOnce>
    </Parallel>
  </BehaviorTree>
</root>
