<?xml version="1.0"?>
<!DOCTYPE root [
<!ENTITY a "aaaaaaaaaa">
<!ENTITY b "&a;&a;&a;&a;&a;&a;&a;&a;&a;&a;">
<!ENTITY c "&b;&b;&b;&b;&b;&b;&b;&b;&b;&b;">
<!ENTITY d "&c;&c;&c;&c;&c;&c;&c;&c;&c;&c;">
<!ENTITY e "&d;&d;&d;&d;&d;&d;&d;&d;&d;&d;">
<!ENTITY f "&e;&e;&e;&e;&e;&e;&e;&e;&e;&e;">
<!ENTITY g "&f;&f;&f;&f;&f;&f;&f;&f;&f;&f;">
<!ENTITY h "&g;&g;&g;&g;&g;&g;&g;&g;&g;&g;">
<!ENTITY i "&h;&h;&h;&h;&h;&h;&h;&h;&h;&h;">
]>
<root BTCPP_format="4" main_tree_to_execute="Job">
  <BehaviorTree ID="Job">
    <RoleAllocator name="&i;" tasks="t1;t2">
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
