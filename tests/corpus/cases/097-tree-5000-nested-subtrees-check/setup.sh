{ echo '<root BTCPP_format="4" main_tree_to_execute="T0">'
  awk 'BEGIN { for (i = 0; i < 5000; i++) printf "  <BehaviorTree ID=\"T%d\">\n    <SubTree ID=\"%s\"/>\n  </BehaviorTree>\n", i, (i < 4999 ? "T" (i + 1) : "Job") }'
  sed 1d job/tree.xml
} > job/deep.xml
mv job/deep.xml job/tree.xml
