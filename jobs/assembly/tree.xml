<root BTCPP_format="4" main_tree_to_execute="Job">
    <BehaviorTree ID="Job">
        <Sequence name="assembly">
            <RoleAllocator name="group1" tasks="fetch_housing;fetch_board;fetch_screws;fetch_cover">
                <SubTree ID="PAH" name="fetch_housing" task="fetch_housing"/>
                <SubTree ID="PAH" name="fetch_board" task="fetch_board"/>
                <SubTree ID="PAH" name="fetch_screws" task="fetch_screws"/>
                <SubTree ID="PAH" name="fetch_cover" task="fetch_cover"/>
            </RoleAllocator>
            <RoleAllocator name="group2" tasks="mount_board;route_cables;label_box">
                <SubTree ID="PAH" name="mount_board" task="mount_board"/>
                <SubTree ID="PAH" name="route_cables" task="route_cables"/>
                <SubTree ID="PAH" name="label_box" task="label_box"/>
            </RoleAllocator>
            <RoleAllocator name="group3" tasks="screw_cover;label">
                <SubTree ID="PAH" name="screw_cover" task="screw_cover"/>
                <SubTree ID="PAH" name="label" task="label"/>
            </RoleAllocator>
            <RoleAllocator name="group4" tasks="inspect;pack">
                <SubTree ID="PAH" name="inspect" task="inspect"/>
                <SubTree ID="PAH" name="pack" task="pack"/>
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
