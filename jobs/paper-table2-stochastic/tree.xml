<root BTCPP_format="4" main_tree_to_execute="Job">
    <BehaviorTree ID="Job">
        <Sequence name="paper-table2-stochastic">
            <RoleAllocator name="group1" tasks="a1;a2;a3">
                <SubTree ID="PAH" name="a1" task="a1"/>
                <SubTree ID="PAH" name="a2" task="a2"/>
                <SubTree ID="PAH" name="a3" task="a3"/>
            </RoleAllocator>
            <RoleAllocator name="group2" tasks="a4;a5;a6;a7">
                <SubTree ID="PAH" name="a4" task="a4"/>
                <SubTree ID="PAH" name="a5" task="a5"/>
                <SubTree ID="PAH" name="a6" task="a6"/>
                <SubTree ID="PAH" name="a7" task="a7"/>
            </RoleAllocator>
            <RoleAllocator name="group3" tasks="a8;a9;a10;a11;a12">
                <SubTree ID="PAH" name="a8" task="a8"/>
                <SubTree ID="PAH" name="a9" task="a9"/>
                <SubTree ID="PAH" name="a10" task="a10"/>
                <SubTree ID="PAH" name="a11" task="a11"/>
                <SubTree ID="PAH" name="a12" task="a12"/>
            </RoleAllocator>
            <RoleAllocator name="group4" tasks="a13;a14">
                <SubTree ID="PAH" name="a13" task="a13"/>
                <SubTree ID="PAH" name="a14" task="a14"/>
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
