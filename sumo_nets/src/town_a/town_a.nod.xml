<?xml version="1.0" encoding="UTF-8"?>
<nodes>
    <node id="J00" x="104.37" y="84.23" type="traffic_light"/>
    <node id="J01" x="100.60" y="267.12" type="priority"/>
    <node id="J02" x="114.65" y="397.59" type="traffic_light"/>
    <node id="J10" x="246.36" y="79.53" type="priority_stop"/>
    <node id="J11" x="271.67" y="270.30" type="allway_stop"/>
    <node id="J12" x="233.28" y="441.99" type="traffic_light"/>
    <node id="J20" x="444.21" y="107.70" type="traffic_light"/>
    <node id="J21" x="426.75" y="243.50" type="allway_stop"/>
    <node id="J22" x="396.72" y="419.30" type="priority_stop"/>
    <node id="J30" x="592.89" y="84.51" type="allway_stop"/>
    <node id="J31" x="602.01" y="237.13" type="priority"/>
    <node id="J32" x="613.11" y="414.91" type="traffic_light"/>
    <node id="W0" x="-15.63" y="84.23"/>
    <node id="E0" x="712.89" y="84.51"/>
    <node id="W1" x="-19.40" y="267.12"/>
    <node id="E1" x="722.01" y="237.13"/>
    <node id="W2" x="-5.35" y="397.59"/>
    <node id="E2" x="733.11" y="414.91"/>
    <node id="S0" x="104.37" y="-35.77"/>
    <node id="N0" x="114.65" y="517.59"/>
    <node id="S1" x="246.36" y="-40.47"/>
    <node id="N1" x="233.28" y="561.99"/>
    <node id="S2" x="444.21" y="-12.30"/>
    <node id="N2" x="396.72" y="539.30"/>
    <node id="S3" x="592.89" y="-35.49"/>
    <node id="N3" x="613.11" y="534.91"/>
</nodes>
