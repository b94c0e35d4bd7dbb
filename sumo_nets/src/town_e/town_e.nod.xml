<?xml version="1.0" encoding="UTF-8"?>
<nodes>
    <node id="J00" x="225.84" y="268.97" type="allway_stop"/>
    <node id="J01" x="259.07" y="466.77" type="allway_stop"/>
    <node id="J02" x="274.99" y="568.53" type="traffic_light"/>
    <node id="J03" x="241.90" y="770.84" type="allway_stop"/>
    <node id="J10" x="436.25" y="238.17" type="traffic_light"/>
    <node id="J11" x="433.65" y="466.80" type="traffic_light"/>
    <node id="J12" x="465.95" y="596.43" type="traffic_light"/>
    <node id="J13" x="433.39" y="781.67" type="priority"/>
    <node id="J20" x="568.72" y="236.57" type="traffic_light"/>
    <node id="J21" x="565.93" y="444.90" type="priority"/>
    <node id="J22" x="547.10" y="584.78" type="traffic_light"/>
    <node id="J23" x="561.15" y="763.91" type="priority_stop"/>
    <node id="W0" x="105.84" y="268.97"/>
    <node id="E0" x="688.72" y="236.57"/>
    <node id="W1" x="139.07" y="466.77"/>
    <node id="E1" x="685.93" y="444.90"/>
    <node id="W2" x="154.99" y="568.53"/>
    <node id="E2" x="667.10" y="584.78"/>
    <node id="W3" x="121.90" y="770.84"/>
    <node id="E3" x="681.15" y="763.91"/>
    <node id="S0" x="225.84" y="148.97"/>
    <node id="N0" x="241.90" y="890.84"/>
    <node id="S1" x="436.25" y="118.17"/>
    <node id="N1" x="433.39" y="901.67"/>
    <node id="S2" x="568.72" y="116.57"/>
    <node id="N2" x="561.15" y="883.91"/>
</nodes>
