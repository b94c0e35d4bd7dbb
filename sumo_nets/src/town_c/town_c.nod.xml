<?xml version="1.0" encoding="UTF-8"?>
<nodes>
    <node id="J00" x="236.53" y="232.36" type="priority_stop"/>
    <node id="J01" x="236.26" y="396.56" type="allway_stop"/>
    <node id="J02" x="231.51" y="574.37" type="priority"/>
    <node id="J03" x="235.70" y="737.26" type="priority"/>
    <node id="J10" x="387.30" y="266.88" type="traffic_light"/>
    <node id="J11" x="396.14" y="360.58" type="allway_stop"/>
    <node id="J12" x="379.51" y="555.14" type="allway_stop"/>
    <node id="J13" x="409.28" y="763.02" type="priority"/>
    <node id="J20" x="580.84" y="266.32" type="traffic_light"/>
    <node id="J21" x="577.78" y="407.32" type="priority_stop"/>
    <node id="J22" x="580.23" y="560.64" type="traffic_light"/>
    <node id="J23" x="583.04" y="746.87" type="traffic_light"/>
    <node id="J30" x="753.02" y="253.21" type="priority"/>
    <node id="J31" x="736.75" y="378.07" type="priority_stop"/>
    <node id="J32" x="736.76" y="563.49" type="priority_stop"/>
    <node id="J33" x="721.14" y="763.51" type="priority_stop"/>
    <node id="W0" x="116.53" y="232.36"/>
    <node id="E0" x="873.02" y="253.21"/>
    <node id="W1" x="116.26" y="396.56"/>
    <node id="E1" x="856.75" y="378.07"/>
    <node id="W2" x="111.51" y="574.37"/>
    <node id="E2" x="856.76" y="563.49"/>
    <node id="W3" x="115.70" y="737.26"/>
    <node id="E3" x="841.14" y="763.51"/>
    <node id="S0" x="236.53" y="112.36"/>
    <node id="N0" x="235.70" y="857.26"/>
    <node id="S1" x="387.30" y="146.88"/>
    <node id="N1" x="409.28" y="883.02"/>
    <node id="S2" x="580.84" y="146.32"/>
    <node id="N2" x="583.04" y="866.87"/>
    <node id="S3" x="753.02" y="133.21"/>
    <node id="N3" x="721.14" y="883.51"/>
</nodes>
