<root BTCPP_format="4" main_tree_to_execute="MainTree">
  <BehaviorTree ID="MainTree">
    <Sequence>
      <Grasp object="sponge" action="close"/>
      <ExecTrajectory object="sponge" reference="tray" stiffness="low"/>
      <Grasp object="sponge" action="open"/>
    </Sequence>
  </BehaviorTree>
</root>
