<?xml version="1.0" encoding="UTF-8"?>
<root BTCPP_format="4" main_tree_to_execute="MainTree">
  <BehaviorTree ID="MainTree">
    <Sequence>
      <Grasp object="sponge" action="close"/>
      <ExecTrajectory object="sponge" reference="tray" stiffness="medium" target-pose_1="0.9999441158032903;0.009250411648076889;-0.005118120232754499;0.20010257830175956;-0.009204336145945935;0.9999175504489733;0.008953909773795054;0.004079242620929885;0.0052005255973065516;-0.008906300492682295;0.9999468147581879;0.06122472107858593;0.0;0.0;0.0;1.0" duration_1="2.0" target-pose_2="0.9983429308981566;-0.05150894991474573;0.025655806445300227;-0.19829082092728412;0.0506361982410155;0.998152505768087;0.03357902107842951;-0.15016819331713685;-0.027338027605792476;-0.03222426581893295;0.9991067154909208;0.018746885616256544;0.0;0.0;0.0;1.0" duration_2="2.2" target-pose_3="0.9972079797380823;0.0733958365263739;0.013758500183025766;0.0020411353598224387;-0.07327464532762469;0.997270141196915;-0.009115471967809553;-0.00040969900193048325;-0.01438997911059398;0.008081872164227214;0.999863796646082;-0.022379098567074852;0.0;0.0;0.0;1.0" duration_3="1.6" target-pose_4="0.9997070670957932;-0.02337495448311698;0.006276264943370938;-0.2004583585357106;0.023200370325030507;0.9993774115646457;0.026580671006016666;0.002057095832427774;-0.006893679388296323;-0.026427272981918895;0.9996269686374165;0.02312965935805283;0.0;0.0;0.0;1.0" duration_4="1.6" target-pose_5="0.9990738977397537;0.03479504672530535;-0.02531109595572187;-0.005761021770354086;-0.03424880590716443;0.9991776458480035;0.021703716999051208;0.1475578390081639;0.026045463117965892;-0.020816742324997507;0.9994439939736219;-0.048467597558892746;0.0;0.0;0.0;1.0" duration_5="1.8"/>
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
