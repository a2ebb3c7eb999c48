<root BTCPP_format="4" main_tree_to_execute="Main">
  <include path="lib.xml"/>
  <BehaviorTree ID="Main"><ReactiveSequence><KeepRunningUntilFailure><AlwaysFailure/></KeepRunningUntilFailure><SequenceWithMemory><RetryUntilSuccessful num_attempts="2"><AlwaysSuccess/></RetryUntilSuccessful></SequenceWithMemory><ReactiveFallback><ForceFailure><AlwaysSuccess/></ForceFailure><AlwaysSuccess/></ReactiveFallback></ReactiveSequence></BehaviorTree>
</root>
