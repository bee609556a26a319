<root BTCPP_format="4" main_tree_to_execute="MainTree">
  <BehaviorTree ID="MainTree">
    <sequence>
      <Grap object="sponge" action="close"/>
      <ExecuteTrajectory object="sponge" reference="tray" stiffness="low"
                      target-pose_1="top-left corner, above, turning 0°" duration_1="2.0"
                      target-pose_2="top-left corner, touching, turning 0°" duration_2="1.5"
                      target-pose_3="top-right corner, touching, turning 0°" duration_3="2.0"
                      target-pose_4="left-edge mid point, touching, turning 0°" duration_4="2.0"
                      target-pose_5="right-edge mid point, touching, turning 0°" duration_5="2.0"/>
      <Grasp object="sponge" action="open"/>
    </sequence>
  </BehaviorTree>
</root>
