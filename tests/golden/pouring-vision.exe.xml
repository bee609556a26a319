<?xml version="1.0" encoding="UTF-8"?>
<root BTCPP_format="4" main_tree_to_execute="MainTree">
  <BehaviorTree ID="MainTree">
    <Sequence>
      <Grasp object="jug" action="close"/>
      <ExecTrajectory object="jug" reference="glass" stiffness="medium" target-pose_1="0.99997554676046;0.006974240066648187;-0.0005156128502659127;-0.02392367977598826;-0.006981072820784882;0.9998673622123683;-0.01471470709021884;0.004532031924430371;0.00041292056076058277;0.014717946798816644;0.9998915998940271;0.3382136687626888;0.0;0.0;0.0;1.0" duration_1="2.5" target-pose_2="0.6857064973164326;-0.010866496433597599;-0.7277970313166215;0.022591129844828917;0.0038194907566037667;0.9999285073815378;-0.011331002430927958;-0.003248449549747773;0.7278681274986487;0.0049899279541980954;0.6856989788461278;0.08977635464159255;0.0;0.0;0.0;1.0" duration_2="2.0" target-pose_3="0.12344923283253129;-0.0189469322200095;-0.99216999585379;0.01991557482469296;0.0013033803472687552;0.9998199458859242;-0.018930848061769773;-0.004712886353074213;0.9923500330592676;0.0010438237963491387;0.1234517003493768;0.18155380317428965;0.0;0.0;0.0;1.0" duration_3="2.0"/>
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
    </Action>
    <Action ID="Grasp">
      <input_port name="object" type="std::string">name of the manipulated object o_m</input_port>
      <input_port name="action" type="std::string">close or open</input_port>
    </Action>
  </TreeNodesModel>
</root>
