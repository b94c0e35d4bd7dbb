<?xml version="1.0" encoding="UTF-8"?>
<nodes>
    <node id="J00" x="230.62" y="236.59" type="traffic_light"/>
    <node id="J01" x="262.88" y="494.56" type="priority_stop"/>
    <node id="J02" x="262.03" y="869.72" type="traffic_light"/>
    <node id="J10" x="473.79" y="251.78" type="traffic_light"/>
    <node id="J11" x="489.35" y="507.82" type="traffic_light"/>
    <node id="J12" x="516.78" y="841.26" type="allway_stop"/>
    <node id="J20" x="725.97" y="271.99" type="traffic_light"/>
    <node id="J21" x="745.10" y="497.12" type="traffic_light"/>
    <node id="J22" x="741.46" y="854.85" type="priority"/>
    <node id="J30" x="1075.56" y="235.52" type="allway_stop"/>
    <node id="J31" x="1038.65" y="516.44" type="traffic_light"/>
    <node id="J32" x="1055.17" y="884.30" type="traffic_light"/>
    <node id="W0" x="110.62" y="236.59"/>
    <node id="E0" x="1195.56" y="235.52"/>
    <node id="W1" x="142.88" y="494.56"/>
    <node id="E1" x="1158.65" y="516.44"/>
    <node id="W2" x="142.03" y="869.72"/>
    <node id="E2" x="1175.17" y="884.30"/>
    <node id="S0" x="230.62" y="116.59"/>
    <node id="N0" x="262.03" y="989.72"/>
    <node id="S1" x="473.79" y="131.78"/>
    <node id="N1" x="516.78" y="961.26"/>
    <node id="S2" x="725.97" y="151.99"/>
    <node id="N2" x="741.46" y="974.85"/>
    <node id="S3" x="1075.56" y="115.52"/>
    <node id="N3" x="1055.17" y="1004.30"/>
</nodes>
