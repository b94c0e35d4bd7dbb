<?xml version="1.0" encoding="UTF-8"?>
<nodes>
    <node id="J00" x="226.45" y="230.83" type="traffic_light"/>
    <node id="J01" x="225.44" y="508.86" type="traffic_light"/>
    <node id="J02" x="250.69" y="818.77" type="traffic_light"/>
    <node id="J03" x="259.68" y="1166.14" type="priority_stop"/>
    <node id="J10" x="550.62" y="259.57" type="traffic_light"/>
    <node id="J11" x="546.67" y="504.70" type="traffic_light"/>
    <node id="J12" x="572.44" y="800.15" type="traffic_light"/>
    <node id="J13" x="535.97" y="1150.72" type="allway_stop"/>
    <node id="J20" x="861.81" y="272.95" type="traffic_light"/>
    <node id="J21" x="862.47" y="532.29" type="priority_stop"/>
    <node id="J22" x="905.56" y="771.04" type="priority_stop"/>
    <node id="J23" x="876.38" y="1171.08" type="allway_stop"/>
    <node id="W0" x="106.45" y="230.83"/>
    <node id="E0" x="981.81" y="272.95"/>
    <node id="W1" x="105.44" y="508.86"/>
    <node id="E1" x="982.47" y="532.29"/>
    <node id="W2" x="130.69" y="818.77"/>
    <node id="E2" x="1025.56" y="771.04"/>
    <node id="W3" x="139.68" y="1166.14"/>
    <node id="E3" x="996.38" y="1171.08"/>
    <node id="S0" x="226.45" y="110.83"/>
    <node id="N0" x="259.68" y="1286.14"/>
    <node id="S1" x="550.62" y="139.57"/>
    <node id="N1" x="535.97" y="1270.72"/>
    <node id="S2" x="861.81" y="152.95"/>
    <node id="N2" x="876.38" y="1291.08"/>
</nodes>
