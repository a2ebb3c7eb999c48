<root BTCPP_format="4" main_tree_to_execute="Job">
    <BehaviorTree ID="Job">
        <Sequence name="kitting-2p">
            <RoleAllocator name="group1" tasks="kit_box;kit_cube">
                <SubTree ID="PAH" name="kit_box" task="kit_box"/>
                <SubTree ID="PAH" name="kit_cube" task="kit_cube"/>
            </RoleAllocator>
            <RoleAllocator name="group2" tasks="place_cap;place_lid">
                <SubTree ID="PAH" name="place_cap" task="place_cap"/>
                <SubTree ID="PAH" name="place_lid" task="place_lid"/>
            </RoleAllocator>
            <RoleAllocator name="group3" tasks="kit_pin;kit_weight">
                <SubTree ID="PAH" name="kit_pin" task="kit_pin"/>
                <SubTree ID="PAH" name="kit_weight" task="kit_weight"/>
            </RoleAllocator>
            <RoleAllocator name="group4" tasks="inspect">
                <SubTree ID="PAH" name="inspect" task="inspect"/>
            </RoleAllocator>
        </Sequence>
    </BehaviorTree>
    <BehaviorTree ID="PAH">
        <Fallback name="pah">
            <Inverter>
                <Fallback name="human_branch">
                    <AgentHandler name="is_robot" task="{task}"/>
                    <Inverter>
                        <HumanCommunication name="tell_human" task="{task}"/>
                    </Inverter>
                </Fallback>
            </Inverter>
            <Sequence name="robot_branch">
                <AgentHandler name="is_robot" task="{task}"/>
                <RobotTask name="robot_task" task="{task}"/>
            </Sequence>
        </Fallback>
    </BehaviorTree>
    <TreeNodesModel>
        <Condition ID="AgentHandler">
            <input_port name="allocation" type="workcell::episode::Allocation" default="{@allocation}">the RoleAllocator's output</input_port>
            <input_port name="task" type="std::string">the task whose allocation to read</input_port>
        </Condition>
        <Action ID="HumanCommunication">
            <input_port name="allocation" type="workcell::episode::Allocation" default="{@allocation}">the RoleAllocator's output</input_port>
            <input_port name="task" type="std::string">the task to run</input_port>
        </Action>
        <Action ID="RobotTask">
            <input_port name="allocation" type="workcell::episode::Allocation" default="{@allocation}">the RoleAllocator's output</input_port>
            <input_port name="task" type="std::string">the task to run</input_port>
        </Action>
        <Control ID="RoleAllocator">
            <output_port name="allocation" type="workcell::episode::Allocation" default="{@allocation}">task -&gt; worker, read by the AgentHandlers</output_port>
            <input_port name="tasks" type="std::vector&lt;std::__cxx11::basic_string&lt;char, std::char_traits&lt;char&gt;, std::allocator&lt;char&gt; &gt;, std::allocator&lt;std::__cxx11::basic_string&lt;char, std::char_traits&lt;char&gt;, std::allocator&lt;char&gt; &gt; &gt; &gt;" default="">the task of each child in order; empty: each child's task port</input_port>
        </Control>
    </TreeNodesModel>
</root>
