<?xml version="1.0" encoding="UTF-8"?>
<nodes>
    <node id="J00" x="200.00" y="200.00" type="traffic_light"/>
    <node id="J10" x="380.00" y="200.00" type="traffic_light"/>
    <node id="J20" x="560.00" y="200.00" type="traffic_light"/>
    <node id="J30" x="740.00" y="200.00" type="traffic_light"/>
    <node id="J01" x="200.00" y="380.00" type="traffic_light"/>
    <node id="J11" x="380.00" y="380.00" type="traffic_light"/>
    <node id="J21" x="560.00" y="380.00" type="traffic_light"/>
    <node id="J31" x="740.00" y="380.00" type="traffic_light"/>
    <node id="J02" x="200.00" y="560.00" type="traffic_light"/>
    <node id="J12" x="380.00" y="560.00" type="traffic_light"/>
    <node id="J22" x="560.00" y="560.00" type="traffic_light"/>
    <node id="J32" x="740.00" y="560.00" type="traffic_light"/>
    <node id="J03" x="200.00" y="740.00" type="traffic_light"/>
    <node id="J13" x="380.00" y="740.00" type="traffic_light"/>
    <node id="J23" x="560.00" y="740.00" type="traffic_light"/>
    <node id="J33" x="740.00" y="740.00" type="traffic_light"/>
    <node id="W0" x="20.00" y="200.00"/>
    <node id="W1" x="20.00" y="380.00"/>
    <node id="W2" x="20.00" y="560.00"/>
    <node id="W3" x="20.00" y="740.00"/>
    <node id="E0" x="920.00" y="200.00"/>
    <node id="E1" x="920.00" y="380.00"/>
    <node id="E2" x="920.00" y="560.00"/>
    <node id="E3" x="920.00" y="740.00"/>
    <node id="S0" x="200.00" y="20.00"/>
    <node id="S1" x="380.00" y="20.00"/>
    <node id="S2" x="560.00" y="20.00"/>
    <node id="S3" x="740.00" y="20.00"/>
    <node id="N0" x="200.00" y="920.00"/>
    <node id="N1" x="380.00" y="920.00"/>
    <node id="N2" x="560.00" y="920.00"/>
    <node id="N3" x="740.00" y="920.00"/>
</nodes>
