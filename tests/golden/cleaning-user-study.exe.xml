<?xml version="1.0" encoding="UTF-8"?>
<root BTCPP_format="4" main_tree_to_execute="MainTree">
  <BehaviorTree ID="MainTree">
    <Sequence>
      <Grasp object="sponge" action="close"/>
      <ExecTrajectory object="sponge" reference="tray" stiffness="medium" target-pose_1="0.9993796467814403;0.02139457926614142;0.027974874030611677;-0.20002048033959657;-0.021031009808334188;0.9996913293121875;-0.01322659156673823;0.1531384298769147;-0.028249216368698635;0.012630046557964522;0.9995211171848738;0.07074158842128848;0.0;0.0;0.0;1.0" duration_1="2.0" target-pose_2="0.7133007948418641;-0.700756257707006;0.011943339668474908;-0.20188086641322914;0.700857923791122;0.7131877967580242;-0.012701858707791992;0.14603801036518463;0.000383062869903133;0.017430830155416556;0.9998479981591855;0.02089224749205197;0.0;0.0;0.0;1.0" duration_2="1.5" target-pose_3="0.7063967812240826;0.707730636288526;-0.01099699663061043;0.19426769400747007;-0.7076468219506843;0.7058028954878279;-0.032836688385012795;0.150441192497635;-0.015477818300778427;0.030977720697885115;0.9994002291179503;0.018093056748740705;0.0;0.0;0.0;1.0" duration_3="2.0" target-pose_4="0.7326907800573789;-0.6804814453423721;-0.010450998213850014;-0.20017356488750293;0.6805063311805418;0.7327406594809925;-0.001503052413843629;0.0018385868228402806;0.008680670602448787;-0.006010697806115254;0.9999442571812567;0.0236578901620545;0.0;0.0;0.0;1.0" duration_4="2.0" target-pose_5="0.06271673772022823;-0.9979610261290475;-0.011849098581353627;0.1981836439719487;0.9979417479872992;0.06254758398127902;0.014144517035182852;-0.0017830182525145613;-0.013374544245911203;-0.01271180811542473;0.9998297512580083;0.019716624624396044;0.0;0.0;0.0;1.0" duration_5="2.0"/>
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
