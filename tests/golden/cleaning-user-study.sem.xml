<?xml version="1.0" encoding="UTF-8"?>
<root BTCPP_format="4" main_tree_to_execute="MainTree">
  <BehaviorTree ID="MainTree">
    <Sequence>
      <Grasp object="sponge" action="close"/>
      <ExecTrajectory object="sponge" reference="tray" stiffness="medium" target-pose_1="top-left corner, above, turning 0°" duration_1="2.0" target-pose_2="top-left corner, above, turning 45°" duration_2="1.5" target-pose_3="top-right corner, above, turning -45°" duration_3="2.0" target-pose_4="left-edge mid point, above, turning 45°" duration_4="2.0" target-pose_5="right-edge mid point, above, turning 90°" duration_5="2.0"/>
      <Grasp object="sponge" action="open"/>
    </Sequence>
  </BehaviorTree>
  <TreeNodesModel>
    <Action ID="ExecTrajectory">
      <input_port name="object" type="std::string">name of the manipulated object o_m</input_port>
      <input_port name="reference" type="std::string">name of the background object o_bkg</input_port>
      <input_port name="stiffness" type="std::string">low, medium or high (1000, 1500, 2000 N/m)</input_port>
      <input_port name="target-pose_1" type="std::string">target pose 1: 16 numbers of T_bkg_m row-major, or a semantic label</input_port>
      <input_port name="duration_1" type="std::string">seconds to reach target pose 1 from the previous one</input_port>
      <input_port name="target-pose_2" type="std::string">target pose 2: 16 numbers of T_bkg_m row-major, or a semantic label</input_port>
      <input_port name="duration_2" type="std::string">seconds to reach target pose 2 from the previous one</input_port>
      <input_port name="target-pose_3" type="std::string">target pose 3: 16 numbers of T_bkg_m row-major, or a semantic label</input_port>
      <input_port name="duration_3" type="std::string">seconds to reach target pose 3 from the previous one</input_port>
      <input_port name="target-pose_4" type="std::string">target pose 4: 16 numbers of T_bkg_m row-major, or a semantic label</input_port>
      <input_port name="duration_4" type="std::string">seconds to reach target pose 4 from the previous one</input_port>
      <input_port name="target-pose_5" type="std::string">target pose 5: 16 numbers of T_bkg_m row-major, or a semantic label</input_port>
      <input_port name="duration_5" type="std::string">seconds to reach target pose 5 from the previous one</input_port>
    </Action>
    <Action ID="Grasp">
      <input_port name="object" type="std::string">name of the manipulated object o_m</input_port>
      <input_port name="action" type="std::string">close or open</input_port>
    </Action>
  </TreeNodesModel>
</root>
