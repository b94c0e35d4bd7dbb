<?xml version="1.0" encoding="UTF-8"?>
<nodes>
    <node id="J00" x="254.37" y="234.23" type="traffic_light"/>
    <node id="J01" x="250.60" y="417.12" type="priority"/>
    <node id="J02" x="264.65" y="547.59" type="traffic_light"/>
    <node id="J10" x="396.36" y="229.53" type="priority_stop"/>
    <node id="J11" x="421.67" y="420.30" type="allway_stop"/>
    <node id="J12" x="383.28" y="591.99" type="traffic_light"/>
    <node id="J20" x="594.21" y="257.70" type="traffic_light"/>
    <node id="J21" x="576.75" y="393.50" type="allway_stop"/>
    <node id="J22" x="546.72" y="569.30" type="priority_stop"/>
    <node id="J30" x="742.89" y="234.51" type="allway_stop"/>
    <node id="J31" x="752.01" y="387.13" type="priority"/>
    <node id="J32" x="763.11" y="564.91" type="traffic_light"/>
    <node id="W0" x="134.37" y="234.23"/>
    <node id="E0" x="862.89" y="234.51"/>
    <node id="W1" x="130.60" y="417.12"/>
    <node id="E1" x="872.01" y="387.13"/>
    <node id="W2" x="144.65" y="547.59"/>
    <node id="E2" x="883.11" y="564.91"/>
    <node id="S0" x="254.37" y="114.23"/>
    <node id="N0" x="264.65" y="667.59"/>
    <node id="S1" x="396.36" y="109.53"/>
    <node id="N1" x="383.28" y="711.99"/>
    <node id="S2" x="594.21" y="137.70"/>
    <node id="N2" x="546.72" y="689.30"/>
    <node id="S3" x="742.89" y="114.51"/>
    <node id="N3" x="763.11" y="684.91"/>
</nodes>
