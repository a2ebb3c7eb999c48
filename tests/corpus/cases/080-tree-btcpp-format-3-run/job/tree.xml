<root BTCPP_format="3" main_tree_to_execute="Job">
  <BehaviorTree ID="Job">
    <RoleAllocator name="group1" tasks="t1;t2">
      <SubTree ID="PAH" task="t1"/>
      <SubTree ID="PAH" task="t2"/>
    </RoleAllocator>
  </BehaviorTree>
  <BehaviorTree ID="PAH">
    <Fallback>
      <Inverter>
        <Fallback>
          <AgentHandler task="{task}"/>
          <Inverter>
            <HumanCommunication task="{task}"/>
          </Inverter>
        </Fallback>
      </Inverter>
      <Sequence>
        <AgentHandler task="{task}"/>
        <RobotTask task="{task}"/>
      </Sequence>
    </Fallback>
  </BehaviorTree>
</root>
