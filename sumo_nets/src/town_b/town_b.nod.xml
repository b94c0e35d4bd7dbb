<?xml version="1.0" encoding="UTF-8"?>
<nodes>
    <node id="J00" x="93.74" y="88.70" type="allway_stop"/>
    <node id="J01" x="115.52" y="230.40" type="traffic_light"/>
    <node id="J02" x="105.07" y="355.19" type="allway_stop"/>
    <node id="J03" x="108.07" y="507.85" type="traffic_light"/>
    <node id="J10" x="254.97" y="83.11" type="priority"/>
    <node id="J11" x="278.26" y="198.81" type="priority_stop"/>
    <node id="J12" x="273.91" y="331.01" type="priority"/>
    <node id="J13" x="267.31" y="517.44" type="priority"/>
    <node id="J20" x="425.79" y="117.12" type="traffic_light"/>
    <node id="J21" x="406.49" y="198.91" type="traffic_light"/>
    <node id="J22" x="451.32" y="352.72" type="priority"/>
    <node id="J23" x="410.11" y="549.95" type="traffic_light"/>
    <node id="W0" x="-26.26" y="88.70"/>
    <node id="E0" x="545.79" y="117.12"/>
    <node id="W1" x="-4.48" y="230.40"/>
    <node id="E1" x="526.49" y="198.91"/>
    <node id="W2" x="-14.93" y="355.19"/>
    <node id="E2" x="571.32" y="352.72"/>
    <node id="W3" x="-11.93" y="507.85"/>
    <node id="E3" x="530.11" y="549.95"/>
    <node id="S0" x="93.74" y="-31.30"/>
    <node id="N0" x="108.07" y="627.85"/>
    <node id="S1" x="254.97" y="-36.89"/>
    <node id="N1" x="267.31" y="637.44"/>
    <node id="S2" x="425.79" y="-2.88"/>
    <node id="N2" x="410.11" y="669.95"/>
</nodes>
