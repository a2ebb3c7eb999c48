<root BTCPP_format="4">
  <BehaviorTree ID="Main">
    <Control ID="Gate" name="g">
      <Action ID="Move" speed="2.5" target="{goal}"/>
      <Condition ID="Ready"/>
      <IfThenElse><Ready/><Move target="{goal}"/><ForceSuccess><Delay delay_msec="5"><AlwaysFailure/></Delay></ForceSuccess></IfThenElse>
    </Control>
  </BehaviorTree>
  <TreeNodesModel>
    <Control ID="Gate"/>
    <Condition ID="Ready"/>
    <Action ID="Move">
      <input_port name="speed" type="double" default="1.0">m/s</input_port>
      <output_port name="target" type="std::string"/>
    </Action>
    <SubTree ID="Main"/>
  </TreeNodesModel>
</root>
