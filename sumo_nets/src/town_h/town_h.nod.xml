<?xml version="1.0" encoding="UTF-8"?>
<nodes>
    <node id="J00" x="264.63" y="265.39" type="traffic_light"/>
    <node id="J01" x="250.62" y="387.54" type="traffic_light"/>
    <node id="J02" x="236.80" y="520.77" type="traffic_light"/>
    <node id="J03" x="243.55" y="720.68" type="allway_stop"/>
    <node id="J10" x="361.66" y="264.69" type="traffic_light"/>
    <node id="J11" x="369.81" y="373.92" type="priority"/>
    <node id="J12" x="360.31" y="570.49" type="priority_stop"/>
    <node id="J13" x="395.13" y="735.16" type="allway_stop"/>
    <node id="J20" x="564.17" y="226.70" type="allway_stop"/>
    <node id="J21" x="549.82" y="387.16" type="traffic_light"/>
    <node id="J22" x="539.17" y="568.21" type="traffic_light"/>
    <node id="J23" x="551.80" y="699.15" type="traffic_light"/>
    <node id="W0" x="144.63" y="265.39"/>
    <node id="E0" x="684.17" y="226.70"/>
    <node id="W1" x="130.62" y="387.54"/>
    <node id="E1" x="669.82" y="387.16"/>
    <node id="W2" x="116.80" y="520.77"/>
    <node id="E2" x="659.17" y="568.21"/>
    <node id="W3" x="123.55" y="720.68"/>
    <node id="E3" x="671.80" y="699.15"/>
    <node id="S0" x="264.63" y="145.39"/>
    <node id="N0" x="243.55" y="840.68"/>
    <node id="S1" x="361.66" y="144.69"/>
    <node id="N1" x="395.13" y="855.16"/>
    <node id="S2" x="564.17" y="106.70"/>
    <node id="N2" x="551.80" y="819.15"/>
</nodes>
