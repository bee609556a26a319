<root BTCPP_format="4" main_tree_to_execute="MainTree">
  <BehaviorTree ID="MainTree">
    <Sequence>
      <Grasp object="sponge" action="close"/>
      <WipeSurface object="sponge" surface="tray" pressure="5N"/>
      <Grasp object="sponge" action="open"/>
    </Sequence>
  </BehaviorTree>
</root>
