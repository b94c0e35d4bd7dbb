<?xml version="1.0" encoding="UTF-8"?>
<nodes>
    <node id="J00" x="237.79" y="261.70" type="allway_stop"/>
    <node id="J01" x="257.92" y="381.84" type="priority"/>
    <node id="J02" x="259.21" y="581.75" type="allway_stop"/>
    <node id="J10" x="392.42" y="230.92" type="priority"/>
    <node id="J11" x="364.71" y="411.76" type="traffic_light"/>
    <node id="J12" x="371.45" y="574.94" type="traffic_light"/>
    <node id="J20" x="569.97" y="256.58" type="priority"/>
    <node id="J21" x="537.24" y="394.26" type="priority"/>
    <node id="J22" x="562.95" y="570.16" type="priority_stop"/>
    <node id="J30" x="734.50" y="231.15" type="traffic_light"/>
    <node id="J31" x="718.77" y="370.85" type="traffic_light"/>
    <node id="J32" x="712.14" y="610.82" type="allway_stop"/>
    <node id="W0" x="117.79" y="261.70"/>
    <node id="E0" x="854.50" y="231.15"/>
    <node id="W1" x="137.92" y="381.84"/>
    <node id="E1" x="838.77" y="370.85"/>
    <node id="W2" x="139.21" y="581.75"/>
    <node id="E2" x="832.14" y="610.82"/>
    <node id="S0" x="237.79" y="141.70"/>
    <node id="N0" x="259.21" y="701.75"/>
    <node id="S1" x="392.42" y="110.92"/>
    <node id="N1" x="371.45" y="694.94"/>
    <node id="S2" x="569.97" y="136.58"/>
    <node id="N2" x="562.95" y="690.16"/>
    <node id="S3" x="734.50" y="111.15"/>
    <node id="N3" x="712.14" y="730.82"/>
</nodes>
