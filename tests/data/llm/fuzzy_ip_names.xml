<root BTCPP_format="4" main_tree_to_execute="MainTree">
  <BehaviorTree ID="MainTree">
    <Sequence>
      <Grasp object="sponge" action="close"/>
      <ExecTrajectory object="sponge" reference="tray" stiffness="low"
                      target-pose_1="top left corner, above, turning 0°" duration_1="2.0"
                      target-pose_2="top left corner, touching, turning 0°" duration_2="1.5"
                      target-pose_3="top right corner, in contact, turning 0°" duration_3="2.0"
                      target-pose_4="left edge midpoint, touching, turning 0°" duration_4="2.0"
                      target-pose_5="right edge middle point, touching, turning 0 degrees" duration_5="2.0"
                      target-pose_6="bottom left corner, touching, turning 0°" duration_6="2.0"
                      target-pose_7="corner bottom right, touching, turning 0°" duration_7="2.0"/>
      <Grasp object="sponge" action="open"/>
    </Sequence>
  </BehaviorTree>
</root>
