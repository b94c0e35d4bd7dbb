<?xml version="1.0" encoding="UTF-8"?>
<nodes>
    <node id="J00" x="86.53" y="82.36" type="priority_stop"/>
    <node id="J01" x="86.26" y="246.56" type="allway_stop"/>
    <node id="J02" x="81.51" y="424.37" type="priority"/>
    <node id="J03" x="85.70" y="587.26" type="priority"/>
    <node id="J10" x="237.30" y="116.88" type="traffic_light"/>
    <node id="J11" x="246.14" y="210.58" type="allway_stop"/>
    <node id="J12" x="229.51" y="405.14" type="allway_stop"/>
    <node id="J13" x="259.28" y="613.02" type="priority"/>
    <node id="J20" x="430.84" y="116.32" type="traffic_light"/>
    <node id="J21" x="427.78" y="257.32" type="priority_stop"/>
    <node id="J22" x="430.23" y="410.64" type="traffic_light"/>
    <node id="J23" x="433.04" y="596.87" type="traffic_light"/>
    <node id="J30" x="603.02" y="103.21" type="priority"/>
    <node id="J31" x="586.75" y="228.07" type="priority_stop"/>
    <node id="J32" x="586.76" y="413.49" type="priority_stop"/>
    <node id="J33" x="571.14" y="613.51" type="priority_stop"/>
    <node id="W0" x="-33.47" y="82.36"/>
    <node id="E0" x="723.02" y="103.21"/>
    <node id="W1" x="-33.74" y="246.56"/>
    <node id="E1" x="706.75" y="228.07"/>
    <node id="W2" x="-38.49" y="424.37"/>
    <node id="E2" x="706.76" y="413.49"/>
    <node id="W3" x="-34.30" y="587.26"/>
    <node id="E3" x="691.14" y="613.51"/>
    <node id="S0" x="86.53" y="-37.64"/>
    <node id="N0" x="85.70" y="707.26"/>
    <node id="S1" x="237.30" y="-3.12"/>
    <node id="N1" x="259.28" y="733.02"/>
    <node id="S2" x="430.84" y="-3.68"/>
    <node id="N2" x="433.04" y="716.87"/>
    <node id="S3" x="603.02" y="-16.79"/>
    <node id="N3" x="571.14" y="733.51"/>
</nodes>
