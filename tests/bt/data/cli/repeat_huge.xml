<root BTCPP_format="4">
  <BehaviorTree ID="Main">
    <Repeat num_cycles="2147483647">
      <AlwaysSuccess/>
    </Repeat>
  </BehaviorTree>
</root>
