<?xml version="1.0" encoding="UTF-8"?>
<nodes>
    <node id="J00" x="257.89" y="237.94" type="priority"/>
    <node id="J01" x="256.75" y="378.27" type="priority_stop"/>
    <node id="J02" x="240.10" y="550.26" type="traffic_light"/>
    <node id="J03" x="232.10" y="724.03" type="allway_stop"/>
    <node id="J10" x="389.43" y="264.46" type="traffic_light"/>
    <node id="J11" x="421.73" y="390.44" type="priority_stop"/>
    <node id="J12" x="418.60" y="573.88" type="priority_stop"/>
    <node id="J13" x="407.29" y="688.23" type="priority_stop"/>
    <node id="J20" x="555.20" y="256.34" type="allway_stop"/>
    <node id="J21" x="547.17" y="388.98" type="allway_stop"/>
    <node id="J22" x="547.85" y="546.41" type="traffic_light"/>
    <node id="J23" x="571.75" y="704.25" type="traffic_light"/>
    <node id="J30" x="706.87" y="257.15" type="allway_stop"/>
    <node id="J31" x="733.14" y="392.41" type="traffic_light"/>
    <node id="J32" x="687.92" y="582.20" type="allway_stop"/>
    <node id="J33" x="727.35" y="726.37" type="allway_stop"/>
    <node id="W0" x="137.89" y="237.94"/>
    <node id="E0" x="826.87" y="257.15"/>
    <node id="W1" x="136.75" y="378.27"/>
    <node id="E1" x="853.14" y="392.41"/>
    <node id="W2" x="120.10" y="550.26"/>
    <node id="E2" x="807.92" y="582.20"/>
    <node id="W3" x="112.10" y="724.03"/>
    <node id="E3" x="847.35" y="726.37"/>
    <node id="S0" x="257.89" y="117.94"/>
    <node id="N0" x="232.10" y="844.03"/>
    <node id="S1" x="389.43" y="144.46"/>
    <node id="N1" x="407.29" y="808.23"/>
    <node id="S2" x="555.20" y="136.34"/>
    <node id="N2" x="571.75" y="824.25"/>
    <node id="S3" x="706.87" y="137.15"/>
    <node id="N3" x="727.35" y="846.37"/>
</nodes>
