<?xml version="1.0" encoding="UTF-8"?>
<root BTCPP_format="4" main_tree_to_execute="MainTree">
  <BehaviorTree ID="MainTree">
    <Sequence>
      <Grasp object="jug" action="close"/>
      <ExecTrajectory object="jug" reference="glass" stiffness="medium" target-pose_1="0.9998226154950588;0.013904817329290775;0.012704078071984419;-0.029192855274112132;-0.013972530603839347;0.9998885603852651;0.005256919174484889;-0.003612028470286608;-0.012629565833582455;-0.005433494798133973;0.999905481133659;0.3386977309939437;0.0;0.0;0.0;1.0" duration_1="2.5" target-pose_2="0.7099741547390863;-0.0062914979487698995;-0.7041996284123415;0.027831908392800735;0.007525308588986493;0.9999707772671378;-0.0013469752767806835;0.0037874157471478862;0.7041875242669098;-0.004343001878465679;0.710000752817575;0.26964453937428895;0.0;0.0;0.0;1.0" duration_2="2.0" target-pose_3="0.09692738824594882;0.018917751733729223;-0.9951116520658175;0.03146659383520388;-0.001454781202908654;0.9998209707583402;0.018865578271083802;0.0026754344782969485;0.9952903923074267;-0.0003809215033449484;0.09693755659875858;0.18159384266574524;0.0;0.0;0.0;1.0" duration_3="2.0" target-pose_4="0.9999742365196019;0.0008176077691608987;0.007131466509408875;-0.028461107760237983;-0.0008992487170925753;0.9999340158544263;0.011452304963823337;-0.0010903011495481446;-0.007121632452171344;-0.011458422874698466;0.9999089893067471;0.34019299472208414;0.0;0.0;0.0;1.0" duration_4="2.5"/>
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
    </Action>
    <Action ID="Grasp">
      <input_port name="object" type="std::string">name of the manipulated object o_m</input_port>
      <input_port name="action" type="std::string">close or open</input_port>
    </Action>
  </TreeNodesModel>
</root>
