<root BTCPP_format="4" main_tree_to_execute="Main">
  <!-- Dribble is declared for Groot2 but no code registers it: the coach cannot build this. -->
  <BehaviorTree ID="Main">
    <Sequence>
      <AlwaysSuccess/>
      <Dribble/>
    </Sequence>
  </BehaviorTree>
  <TreeNodesModel>
    <Action ID="Dribble"/>
  </TreeNodesModel>
</root>
