<?xml version="1.0" encoding="UTF-8"?>
<nodes>
    <node id="J00" x="246.19" y="251.50" type="traffic_light"/>
    <node id="J01" x="231.52" y="569.32" type="traffic_light"/>
    <node id="J02" x="247.23" y="824.14" type="priority"/>
    <node id="J03" x="247.75" y="1197.12" type="priority_stop"/>
    <node id="J10" x="617.27" y="260.50" type="priority"/>
    <node id="J11" x="634.04" y="585.36" type="traffic_light"/>
    <node id="J12" x="649.69" y="831.04" type="priority"/>
    <node id="J13" x="615.86" y="1235.04" type="traffic_light"/>
    <node id="J20" x="1034.21" y="257.90" type="traffic_light"/>
    <node id="J21" x="1035.80" y="608.26" type="traffic_light"/>
    <node id="J22" x="1022.89" y="851.08" type="allway_stop"/>
    <node id="J23" x="1023.19" y="1224.48" type="traffic_light"/>
    <node id="J30" x="1420.57" y="240.72" type="priority"/>
    <node id="J31" x="1391.83" y="583.43" type="priority_stop"/>
    <node id="J32" x="1423.44" y="842.62" type="priority"/>
    <node id="J33" x="1409.92" y="1228.00" type="priority_stop"/>
    <node id="W0" x="126.19" y="251.50"/>
    <node id="E0" x="1540.57" y="240.72"/>
    <node id="W1" x="111.52" y="569.32"/>
    <node id="E1" x="1511.83" y="583.43"/>
    <node id="W2" x="127.23" y="824.14"/>
    <node id="E2" x="1543.44" y="842.62"/>
    <node id="W3" x="127.75" y="1197.12"/>
    <node id="E3" x="1529.92" y="1228.00"/>
    <node id="S0" x="246.19" y="131.50"/>
    <node id="N0" x="247.75" y="1317.12"/>
    <node id="S1" x="617.27" y="140.50"/>
    <node id="N1" x="615.86" y="1355.04"/>
    <node id="S2" x="1034.21" y="137.90"/>
    <node id="N2" x="1023.19" y="1344.48"/>
    <node id="S3" x="1420.57" y="120.72"/>
    <node id="N3" x="1409.92" y="1348.00"/>
</nodes>
