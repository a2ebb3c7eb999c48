<root BTCPP_format="4"><!-- a comment --><BehaviorTree ID="Main"><AlwaysSuccess name="&amp;&lt;&#65;&#x42;&unknown;"/><![CDATA[ <x> ]]></BehaviorTree></root>
