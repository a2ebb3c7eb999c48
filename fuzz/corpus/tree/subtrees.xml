<?xml version="1.0"?>
<root BTCPP_format="4" main_tree_to_execute="Main">
  <BehaviorTree ID="Main">
    <Sequence name="top">
      <SetBlackboard value="3" output_key="n"/>
      <SubTree ID="Child" count="{n}" _autoremap="true"/>
      <Fallback><AlwaysFailure/><Inverter><AlwaysFailure/></Inverter></Fallback>
    </Sequence>
  </BehaviorTree>
  <BehaviorTree ID="Child">
    <Parallel success_count="1" failure_count="1">
      <Repeat num_cycles="{count}"><AlwaysSuccess/></Repeat>
      <Timeout msec="100"><Sleep msec="10"/></Timeout>
    </Parallel>
  </BehaviorTree>
</root>
