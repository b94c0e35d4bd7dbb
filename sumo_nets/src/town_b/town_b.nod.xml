<?xml version="1.0" encoding="UTF-8"?>
<nodes>
    <node id="J00" x="243.74" y="238.70" type="allway_stop"/>
    <node id="J01" x="265.52" y="380.40" type="traffic_light"/>
    <node id="J02" x="255.07" y="505.19" type="allway_stop"/>
    <node id="J03" x="258.07" y="657.85" type="traffic_light"/>
    <node id="J10" x="404.97" y="233.11" type="priority"/>
    <node id="J11" x="428.26" y="348.81" type="priority_stop"/>
    <node id="J12" x="423.91" y="481.01" type="priority"/>
    <node id="J13" x="417.31" y="667.44" type="priority"/>
    <node id="J20" x="575.79" y="267.12" type="traffic_light"/>
    <node id="J21" x="556.49" y="348.91" type="traffic_light"/>
    <node id="J22" x="601.32" y="502.72" type="priority"/>
    <node id="J23" x="560.11" y="699.95" type="traffic_light"/>
    <node id="W0" x="123.74" y="238.70"/>
    <node id="E0" x="695.79" y="267.12"/>
    <node id="W1" x="145.52" y="380.40"/>
    <node id="E1" x="676.49" y="348.91"/>
    <node id="W2" x="135.07" y="505.19"/>
    <node id="E2" x="721.32" y="502.72"/>
    <node id="W3" x="138.07" y="657.85"/>
    <node id="E3" x="680.11" y="699.95"/>
    <node id="S0" x="243.74" y="118.70"/>
    <node id="N0" x="258.07" y="777.85"/>
    <node id="S1" x="404.97" y="113.11"/>
    <node id="N1" x="417.31" y="787.44"/>
    <node id="S2" x="575.79" y="147.12"/>
    <node id="N2" x="560.11" y="819.95"/>
</nodes>
